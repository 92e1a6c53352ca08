# Cold n-heptane drop on a 24 degC polished stainless-steel wall, the conditions of
# Chandra & Avedisian (1991), Proc. R. Soc. Lond. A 432:13 (D0 = 1.5 mm, U0 = 0.93 m/s, 1 atm).
# The quick-start case: 3-D at 20 particles per diameter, a few minutes on 2 cores.
name: chandra-24C
description: n-heptane, 1.5 mm, 0.93 m/s onto stainless steel at 24 degC, 1 atm
drop:
  fluid: n-heptane
  diameter: 1.5 mm
  velocity: 0.93 m/s
  temperature: 24 degC
wall:
  material: stainless-steel
  temperature: 24 degC
  contact_angle: 30 deg
  inclination: 0 deg
ambient:
  gas: air
  pressure: 1 atm
  temperature: 24 degC
numerics:
  dimension: 3
  particles_per_diameter: 20
  kernel: hyperbolic
  end_time: 8 ms
  output_interval: 0.5 ms
  sample_interval: 0.02 ms
physics:
  gravity: true
  viscosity: true

# The default case in planar 2-D with ambient-gas particles: n-heptane in air at 1 atm (density ratio
# 576, liquid-gas multiphase), through the spreading phase. A quick look at what the gas does; minutes
# on 2 cores, against seconds without gas (the gas's sound speed is 24 x the liquid's, and so is the
# number of steps, over ten times the particles). A planar sheet spreads much further than a drop
# (validation/results/impact-chandra-24C.json: 2.6 x beta_max at 24 per D0), hence the wide box; a run
# whose liquid reaches the box's periodic edge stops and says so.
extends: chandra-24C.yaml
name: chandra-24C-gas-2d
description: n-heptane, 1.5 mm, 0.93 m/s onto stainless steel at 24 degC, in air particles, planar 2-D
physics:
  ambient_gas: true
numerics:
  dimension: 2
  domain_radius: 5
  gas_height: 1.3
  end_time: 3 ms

"""From a case to particles and solver parameters: the drop, the wall, and the terms the case needs.

The impact is computed in the frame of the wall: the wall is the plane z = 0 (last axis), the drop
falls onto it along -z. An inclined wall (``wall.inclination`` = alpha) is the same wall with gravity
and the drop velocity turned by alpha: the drop still falls vertically in the laboratory, so it meets
the wall with normal speed U0 cos(alpha) and tangential speed U0 sin(alpha) down the slope (+x).
"""
import math
from dataclasses import dataclass

import numpy as np

from .fluids import load_fluid
from .geometry import flat_wall, lattice_in_ball, wall_layers_needed
from .sph.params import make_params
from .sph.state import ParticleState
from .sph.timestep import StepCoefficients

STANDARD_GRAVITY = 9.80665  # m/s^2
INITIAL_GAP = 1.0           # gap between drop and wall at t0, in particle spacings


@dataclass
class Scene:
    """Everything the run loop needs: particles, parameters, and how to read the result."""

    state: ParticleState
    prm: object              # sph.params.SPHParams
    coeffs: StepCoefficients
    diameter: float          # D0 (m)
    speed: float             # U0 (m/s)
    dx: float                # particle spacing (m)
    contact_time: float      # simulated time at which the drop nominally touches the wall (s)
    end_time: float          # simulated end time (s)
    containment: tuple       # (lower, upper) per axis for the leak check
    containment_hint: str
    liquid: object           # fluids.LiquidState used
    notes: list              # what this case leaves out, stated in the outputs


def impact_scene(case):
    """Build the drop-impact scene of ``case`` (see module docstring for the frame)."""
    drop, wall, amb, num, phys = case.drop, case.wall, case.ambient, case.numerics, case.physics
    dim = num.dimension
    liquid = load_fluid(drop.fluid).liquid(drop.temperature, amb.pressure)
    d0, u0 = drop.diameter, drop.velocity
    dx = d0 / num.particles_per_diameter
    h = num.smoothing_ratio * dx

    alpha = math.radians(wall.inclination)
    g = STANDARD_GRAVITY if phys.gravity else 0.0
    gravity = np.zeros(dim)
    gravity[0], gravity[-1] = g * math.sin(alpha), -g * math.cos(alpha)
    velocity = np.zeros(dim)
    velocity[0], velocity[-1] = u0 * math.sin(alpha), -u0 * math.cos(alpha)

    gap = INITIAL_GAP * dx
    x = lattice_in_ball(d0, dx, dim, centre=[0.0] * (dim - 1) + [0.5 * d0 + gap])
    x[:, -1] += (gap + 0.5 * dx) - x[:, -1].min()          # lowest particle one half-spacing above the gap
    n = x.shape[0]
    volume = math.pi * d0 ** 3 / 6.0 if dim == 3 else math.pi * d0 ** 2 / 4.0
    mass = np.full(n, liquid.rho * volume / n)               # exact drop mass (per unit depth in 2-D)
    layers = wall_layers_needed(h, dx)
    half_width = num.domain_radius * d0
    wall_x = flat_wall(half_width, dx, dim, layers)

    u_ref = math.sqrt(u0 * u0 + 2.0 * g * d0)
    c0 = num.sound_speed_factor * u_ref
    prm = make_params(dim, num.kernel, dx, num.smoothing_ratio, liquid.rho, c0, eos=num.eos,
                      mu=liquid.mu if phys.viscosity else 0.0, alpha=num.artificial_viscosity,
                      delta=num.density_diffusion, gravity=gravity, shift=num.shifting)
    state = ParticleState(x=x, v=np.tile(velocity, (n, 1)), rho=np.full(n, liquid.rho), m=mass,
                          ids=np.arange(n), wall_x=wall_x, wall_v=np.zeros_like(wall_x), wall_volume=dx ** dim)
    contact_time = gap / (u0 * math.cos(alpha))
    lower = np.full(dim, -half_width)
    upper = np.full(dim, half_width)
    lower[-1], upper[-1] = -0.5 * dx, np.inf
    notes = ["surface tension is off: spreading is not limited by capillarity (it arrives with the "
             "multiphase/surface-tension issue)"]
    if abs(wall.temperature - drop.temperature) > 1e-9:
        notes.append("isothermal run: wall.temperature is recorded but heat transfer is off")
    notes.append(f"wall.contact_angle = {wall.contact_angle:g} deg has no effect without surface tension")
    if dim == 2:
        notes.append("planar 2-D: a cylinder of liquid, not a round drop; use 3-D for comparisons with experiments")
    return Scene(state=state, prm=prm, coeffs=StepCoefficients(cfl=num.cfl), diameter=d0, speed=u0, dx=dx,
                 contact_time=contact_time, end_time=contact_time + num.end_time,
                 containment=(lower, upper),
                 containment_hint=(f"The wall spans +-{half_width:.4g} m ({num.domain_radius:g} D0) and liquid "
                                   "beyond its edge is lost: raise numerics.domain_radius if the liquid spread "
                                   "that far, otherwise it went through the wall."),
                 liquid=liquid, notes=notes)

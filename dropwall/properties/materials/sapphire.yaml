# sapphire (single-crystal aluminium oxide) at 300 K
name: sapphire
density: 3970.0        # kg/m^3
heat_capacity: 765.0   # J/(kg K)
conductivity: 46.0     # W/(m K)
sources:
  - "Incropera, DeWitt, Bergman & Lavine, Fundamentals of Heat and Mass Transfer, 6th ed. (2007), Table A.2 (aluminum oxide, sapphire, 300 K)"

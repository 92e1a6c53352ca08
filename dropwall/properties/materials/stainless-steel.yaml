# AISI 304 stainless steel at 300 K
name: stainless-steel
density: 7900.0        # kg/m^3
heat_capacity: 477.0   # J/(kg K)
conductivity: 14.9     # W/(m K)
sources:
  - "Incropera, DeWitt, Bergman & Lavine, Fundamentals of Heat and Mass Transfer, 6th ed. (2007), Table A.1 (AISI 304, 300 K)"

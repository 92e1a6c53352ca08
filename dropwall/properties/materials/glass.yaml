# borosilicate (Pyrex) glass at 300 K
name: glass
density: 2225.0
heat_capacity: 835.0
conductivity: 1.4
sources:
  - "Incropera, DeWitt, Bergman & Lavine, Fundamentals of Heat and Mass Transfer, 6th ed. (2007), Table A.3 (glass, Pyrex, 300 K)"

# Liquid fluid card: n-dodecane (diesel surrogate, e.g. the ECN Spray A fuel).
# Data only; read and checked by dropwall.fluids (see properties/README.md).
display_name: n-Dodecane
coolprop_name: n-Dodecane       # CoolProp HEOS backend
cas: 112-40-3                   # thermo / chemicals identifier
molar_mass: 0.17033484          # kg/mol, as in the CoolProp EOS
notes: >
  The critical pressure is 1.82 MPa: a drop case above 18 bar is refused (no
  boiling point, no saturation curve).
diffusion_volume:               # Fuller et al. vapour-gas diffusivity (dropwall.property_tables)
  value: 250.86
  source: "C12H26: 12 C x 15.9 + 26 H x 2.31; atomic diffusion volumes of E.N. Fuller, K. Ensley, J.C. Giddings (1969), J. Phys. Chem. 73:3679-3685, doi:10.1021/j100845a020, as tabulated in B.E. Poling, J.M. Prausnitz, J.P. O'Connell (2001), The Properties of Gases and Liquids, 5th ed., McGraw-Hill, Table 11-1"
sources:
  - quantities: [rho, cp, p_sat, h_fg, T_sat]
    provider: CoolProp
    model: EOS
    keys: [Lemmon-EF-2004]
    cite:
      - "E.W. Lemmon, M.L. Huber (2004), Thermodynamic Properties of n-Dodecane, Energy Fuels 18:960-967, doi:10.1021/ef0341062"
  - quantities: [mu]
    provider: CoolProp
    model: VISCOSITY
    keys: [Huber-EF-2004]
    cite:
      - "M.L. Huber, A. Laesecke, R. Perkins (2004), Transport Properties of n-Dodecane, Energy Fuels 18:968-975, doi:10.1021/ef034109e"
  - quantities: [k]
    provider: CoolProp
    model: CONDUCTIVITY
    keys: [Huber-EF-2004]
    cite:
      - "M.L. Huber, A. Laesecke, R. Perkins (2004), Transport Properties of n-Dodecane, Energy Fuels 18:968-975, doi:10.1021/ef034109e"
  - quantities: [sigma]
    provider: CoolProp
    model: SURFACE_TENSION
    keys: [Mulero-JPCRD-2012]
    cite:
      - "A. Mulero, I. Cachadina, M.I. Parra (2012), Recommended Correlations for the Surface Tension of Common Fluids, J. Phys. Chem. Ref. Data 41:043105, doi:10.1063/1.4768782"

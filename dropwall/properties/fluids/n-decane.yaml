# Liquid fluid card: n-decane (jet-fuel / diesel surrogate component).
# Data only; read and checked by dropwall.fluids (see properties/README.md).
display_name: n-Decane
coolprop_name: n-Decane         # CoolProp HEOS backend
cas: 124-18-5                   # thermo / chemicals identifier
molar_mass: 0.14228168          # kg/mol, as in the CoolProp EOS
notes: >
  The critical pressure is 2.10 MPa: a 20 bar case sits at 0.95 p_c, where the boiling
  point (611 K) is 7 K below the critical temperature.
diffusion_volume:               # Fuller et al. vapour-gas diffusivity (dropwall.property_tables)
  value: 209.82
  source: "C10H22: 10 C x 15.9 + 22 H x 2.31; atomic diffusion volumes of E.N. Fuller, K. Ensley, J.C. Giddings (1969), J. Phys. Chem. 73:3679-3685, doi:10.1021/j100845a020, as tabulated in B.E. Poling, J.M. Prausnitz, J.P. O'Connell (2001), The Properties of Gases and Liquids, 5th ed., McGraw-Hill, Table 11-1"
sources:
  - quantities: [rho, cp, p_sat, h_fg, T_sat]
    provider: CoolProp
    model: EOS
    keys: [Lemmon-JCED-2006]
    cite:
      - "E.W. Lemmon, R. Span (2006), Short Fundamental Equations of State for 20 Industrial Fluids, J. Chem. Eng. Data 51:785-850, doi:10.1021/je050186n"
  - quantities: [mu]
    provider: CoolProp
    model: VISCOSITY
    keys: [Huber-FPE-2004]
    cite:
      - "M.L. Huber, A. Laesecke, H.W. Xiang (2004), Viscosity correlations for minor constituent fluids in natural gas: n-octane, n-nonane and n-decane, Fluid Phase Equilib. 224:263-270, doi:10.1016/j.fluid.2004.07.012"
  - quantities: [k]
    provider: CoolProp
    model: CONDUCTIVITY
    keys: [Huber-FPE-2005]
    cite:
      - "M.L. Huber, R.A. Perkins (2005), Thermal conductivity correlations for minor constituent fluids in natural gas: n-octane, n-nonane and n-decane, Fluid Phase Equilib. 227:47-55, doi:10.1016/j.fluid.2004.10.031"
  - quantities: [sigma]
    provider: CoolProp
    model: SURFACE_TENSION
    keys: [Mulero-JPCRD-2012]
    cite:
      - "A. Mulero, I. Cachadina, M.I. Parra (2012), Recommended Correlations for the Surface Tension of Common Fluids, J. Phys. Chem. Ref. Data 41:043105, doi:10.1063/1.4768782"

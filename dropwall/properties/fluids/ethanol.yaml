# Liquid fluid card: ethanol (bio-fuel).
# Data only; read and checked by dropwall.fluids (see properties/README.md).
display_name: Ethanol
coolprop_name: Ethanol          # CoolProp HEOS backend
cas: 64-17-5                    # thermo / chemicals identifier
molar_mass: 0.04606844          # kg/mol, as in the CoolProp EOS
diffusion_volume:               # Fuller et al. vapour-gas diffusivity (dropwall.property_tables)
  value: 51.77
  source: "C2H6O: 2 C x 15.9 + 6 H x 2.31 + 1 O x 6.11; atomic diffusion volumes of E.N. Fuller, K. Ensley, J.C. Giddings (1969), J. Phys. Chem. 73:3679-3685, doi:10.1021/j100845a020, as tabulated in B.E. Poling, J.M. Prausnitz, J.P. O'Connell (2001), The Properties of Gases and Liquids, 5th ed., McGraw-Hill, Table 11-1"
sources:
  - quantities: [rho, cp, p_sat, h_fg, T_sat]
    provider: CoolProp
    model: EOS
    keys: [Schroeder-JPCRD-2014]
    cite:
      - "J.A. Schroeder, S.G. Penoncello, J.S. Schroeder (2014), A Fundamental Equation of State for Ethanol, J. Phys. Chem. Ref. Data 43:043102, doi:10.1063/1.4895394"
  - quantities: [mu]
    provider: CoolProp
    model: VISCOSITY
    keys: [Kiselev-IECR-2005]
    cite:
      - "S.B. Kiselev, J.F. Ely, I.M. Abdulagatov, M.L. Huber (2005), Generalized SAFT-DFT/DMT Model for the Thermodynamic, Interfacial, and Transport Properties of Associating Fluids: Application for n-Alkanols, Ind. Eng. Chem. Res. 44:6916-6927, doi:10.1021/ie050010e"
  - quantities: [k]
    provider: CoolProp
    model: CONDUCTIVITY
    keys: [Assael-JPCRD-2013-Ethanol]
    cite:
      - "M.J. Assael, E.A. Sykioti, M.L. Huber, R.A. Perkins (2013), Reference Correlation of the Thermal Conductivity of Ethanol from the Triple Point to 600 K and up to 245 MPa, J. Phys. Chem. Ref. Data 42:023102, doi:10.1063/1.4797368"
  - quantities: [sigma]
    provider: CoolProp
    model: SURFACE_TENSION
    keys: [Mulero-JPCRD-2012]
    cite:
      - "A. Mulero, I. Cachadina, M.I. Parra (2012), Recommended Correlations for the Surface Tension of Common Fluids, J. Phys. Chem. Ref. Data 41:043105, doi:10.1063/1.4768782"

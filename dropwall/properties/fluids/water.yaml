# Liquid fluid card: water (IAPWS formulations as implemented in CoolProp).
# Data only; read and checked by dropwall.fluids (see properties/README.md).
display_name: Water
coolprop_name: Water            # CoolProp HEOS backend
cas: 7732-18-5                  # thermo / chemicals identifier
molar_mass: 0.018015268         # kg/mol, as in the CoolProp EOS
notes: >
  CoolProp's water surface tension is the Mulero et al. (2012) fit, not the
  IAPWS 2014 release; the two differ by about 0.1 % at room temperature.
diffusion_volume:               # Fuller et al. vapour-gas diffusivity (dropwall.property_tables)
  value: 13.1
  source: "H2O: molecular diffusion volume of water (not the atomic sum); atomic diffusion volumes of E.N. Fuller, K. Ensley, J.C. Giddings (1969), J. Phys. Chem. 73:3679-3685, doi:10.1021/j100845a020, as tabulated in B.E. Poling, J.M. Prausnitz, J.P. O'Connell (2001), The Properties of Gases and Liquids, 5th ed., McGraw-Hill, Table 11-1"
sources:
  - quantities: [rho, cp, p_sat, h_fg, T_sat]
    provider: CoolProp
    model: EOS
    keys: [Wagner-JPCRD-2002]
    cite:
      - "W. Wagner, A. Pruss (2002), The IAPWS Formulation 1995 for the Thermodynamic Properties of Ordinary Water Substance for General and Scientific Use, J. Phys. Chem. Ref. Data 31:387-535, doi:10.1063/1.1461829"
  - quantities: [mu]
    provider: CoolProp
    model: VISCOSITY
    keys: [Huber-JPCRD-2009]
    cite:
      - "M.L. Huber, R.A. Perkins, A. Laesecke, D.G. Friend, J.V. Sengers, M.J. Assael, I.N. Metaxa, E. Vogel, R. Mares, K. Miyagawa (2009), New International Formulation for the Viscosity of H2O, J. Phys. Chem. Ref. Data 38:101-125, doi:10.1063/1.3088050 (IAPWS 2008)"
  - quantities: [k]
    provider: CoolProp
    model: CONDUCTIVITY
    keys: [Huber-JPCRD-2012]
    cite:
      - "M.L. Huber, R.A. Perkins, D.G. Friend, J.V. Sengers, M.J. Assael, I.N. Metaxa, K. Miyagawa, R. Hellmann, E. Vogel (2012), New International Formulation for the Thermal Conductivity of H2O, J. Phys. Chem. Ref. Data 41:033102, doi:10.1063/1.4738955 (IAPWS 2011)"
  - quantities: [sigma]
    provider: CoolProp
    model: SURFACE_TENSION
    keys: [Mulero-JPCRD-2012]
    cite:
      - "A. Mulero, I. Cachadina, M.I. Parra (2012), Recommended Correlations for the Surface Tension of Common Fluids, J. Phys. Chem. Ref. Data 41:043105, doi:10.1063/1.4768782"

# Ambient gas card: nitrogen (inert pressurised-chamber gas).
# Data only; read and checked by dropwall.fluids (see properties/README.md).
display_name: Nitrogen
coolprop_name: Nitrogen         # CoolProp HEOS backend
cas: 7727-37-9                  # thermo / chemicals identifier
molar_mass: 0.02801348          # kg/mol, as in the CoolProp EOS
diffusion_volume:               # Fuller et al. vapour-gas diffusivity (dropwall.property_tables)
  value: 18.5
  source: "N2: molecular diffusion volume; atomic diffusion volumes of E.N. Fuller, K. Ensley, J.C. Giddings (1969), J. Phys. Chem. 73:3679-3685, doi:10.1021/j100845a020, as tabulated in B.E. Poling, J.M. Prausnitz, J.P. O'Connell (2001), The Properties of Gases and Liquids, 5th ed., McGraw-Hill, Table 11-1"
sources:
  - quantities: [rho, cp]
    provider: CoolProp
    model: EOS
    keys: [Span-JPCRD-2000]
    cite:
      - "R. Span, E.W. Lemmon, R.T. Jacobsen, W. Wagner, A. Yokozeki (2000), A Reference Equation of State for the Thermodynamic Properties of Nitrogen for Temperatures from 63.151 to 1000 K and Pressures to 2200 MPa, J. Phys. Chem. Ref. Data 29:1361-1433, doi:10.1063/1.1349047"
  - quantities: [mu]
    provider: CoolProp
    model: VISCOSITY
    keys: [Lemmon-IJT-2004]
    cite:
      - "E.W. Lemmon, R.T. Jacobsen (2004), Viscosity and Thermal Conductivity Equations for Nitrogen, Oxygen, Argon, and Air, Int. J. Thermophys. 25:21-69, doi:10.1023/B:IJOT.0000022327.04529.f3"
  - quantities: [k]
    provider: CoolProp
    model: CONDUCTIVITY
    keys: [Lemmon-IJT-2004]
    cite:
      - "E.W. Lemmon, R.T. Jacobsen (2004), Viscosity and Thermal Conductivity Equations for Nitrogen, Oxygen, Argon, and Air, Int. J. Thermophys. 25:21-69, doi:10.1023/B:IJOT.0000022327.04529.f3"

# Ambient gas card: dry air as CoolProp's pseudo-pure fluid (fixed composition).
# Data only; read and checked by dropwall.fluids (see properties/README.md).
display_name: Air (dry, pseudo-pure)
coolprop_name: Air              # CoolProp HEOS backend, pseudo-pure fluid
cas: 132259-10-0                # CAS of air; thermo/chemicals have no pure-compound entry for it
molar_mass: 0.02896546          # kg/mol, as in the CoolProp EOS
diffusion_volume:               # Fuller et al. vapour-gas diffusivity (dropwall.property_tables)
  value: 19.7
  source: "air: molecular diffusion volume; atomic diffusion volumes of E.N. Fuller, K. Ensley, J.C. Giddings (1969), J. Phys. Chem. 73:3679-3685, doi:10.1021/j100845a020, as tabulated in B.E. Poling, J.M. Prausnitz, J.P. O'Connell (2001), The Properties of Gases and Liquids, 5th ed., McGraw-Hill, Table 11-1"
sources:
  - quantities: [rho, cp]
    provider: CoolProp
    model: EOS
    keys: [Lemmon-JPCRD-2000]
    cite:
      - "E.W. Lemmon, R.T. Jacobsen, S.G. Penoncello, D.G. Friend (2000), Thermodynamic Properties of Air and Mixtures of Nitrogen, Argon, and Oxygen from 60 to 2000 K at Pressures to 2000 MPa, J. Phys. Chem. Ref. Data 29:331-385, doi:10.1063/1.1285884"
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

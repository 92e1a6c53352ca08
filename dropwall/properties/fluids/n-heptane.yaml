# Liquid fluid card: n-heptane (diesel/gasoline surrogate fuel).
# Data only; read and checked by dropwall.fluids (see properties/README.md).
display_name: n-Heptane
coolprop_name: n-Heptane        # CoolProp HEOS backend
cas: 142-82-5                   # thermo / chemicals identifier
molar_mass: 0.100202            # kg/mol, as in the CoolProp EOS
notes: >
  CoolProp 8 reports the critical point of the EOS itself (541.23 K, 2.774 MPa),
  not the reducing values of Span & Wagner (540.13 K, 2.736 MPa); the property
  layer uses the EOS critical point so that T_sat(p) is defined up to p_c.
diffusion_volume:               # Fuller et al. vapour-gas diffusivity (dropwall.property_tables)
  value: 148.26
  source: "C7H16: 7 C x 15.9 + 16 H x 2.31; atomic diffusion volumes of E.N. Fuller, K. Ensley, J.C. Giddings (1969), J. Phys. Chem. 73:3679-3685, doi:10.1021/j100845a020, as tabulated in B.E. Poling, J.M. Prausnitz, J.P. O'Connell (2001), The Properties of Gases and Liquids, 5th ed., McGraw-Hill, Table 11-1"
sources:
  - quantities: [rho, cp, p_sat, h_fg, T_sat]
    provider: CoolProp
    model: EOS
    keys: [Span-IJT-2003B, Jaeschke-IJT-1995]
    cite:
      - "R. Span, W. Wagner (2003), Equations of State for Technical Applications. II. Results for Nonpolar Fluids, Int. J. Thermophys. 24:41-109, doi:10.1023/A:1022310214958"
      - "M. Jaeschke, P. Schley (1995), Ideal-Gas Thermodynamic Properties for Natural-Gas Applications, Int. J. Thermophys. 16:1381-1392, doi:10.1007/BF02083547 (ideal-gas part)"
  - quantities: [mu]
    provider: CoolProp
    model: VISCOSITY
    keys: [Michailidou-JPCRD-2014-Heptane]
    cite:
      - "E.K. Michailidou, M.J. Assael, M.L. Huber, I.M. Abdulagatov, R.A. Perkins (2014), Reference Correlation of the Viscosity of n-Heptane from the Triple Point to 600 K and up to 248 MPa, J. Phys. Chem. Ref. Data 43:023103, doi:10.1063/1.4875930"
  - quantities: [k]
    provider: CoolProp
    model: CONDUCTIVITY
    keys: [Assael-JPCRD-2013-Heptane]
    cite:
      - "M.J. Assael, I. Bogdanou, S.K. Mylona, M.L. Huber, R.A. Perkins, V. Vesovic (2013), Reference Correlation of the Thermal Conductivity of n-Heptane from the Triple Point to 600 K and up to 250 MPa, J. Phys. Chem. Ref. Data 42:023101, doi:10.1063/1.4794091"
  - quantities: [sigma]
    provider: CoolProp
    model: SURFACE_TENSION
    keys: [Mulero-JPCRD-2012]
    cite:
      - "A. Mulero, I. Cachadina, M.I. Parra (2012), Recommended Correlations for the Surface Tension of Common Fluids, J. Phys. Chem. Ref. Data 41:043105, doi:10.1063/1.4768782"

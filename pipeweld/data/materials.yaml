# Link materials for pipeweld.structure. SI units. Typical room-temperature, short-term values.
# strength: the stress the safety factor is measured against; strength_kind says which one.
pmma:
  label: PMMA (acrylic, Plexiglas), cast sheet
  density: 1190.0           # [kg/m^3]; the paper's 1.19 g/cm^3
  youngs_modulus: 3.2e+9    # tensile modulus [Pa]
  strength: 70.0e+6         # tensile strength at break; PMMA is brittle, no yield [Pa]
  strength_kind: tensile strength
  poisson_ratio: 0.37       # [-], for the shear modulus G = E / (2 (1 + nu))
  source: >-
    Typical datasheet values for cast PMMA sheet: designerdata.nl "PMMA (cast)"
    (density ca. 1.19 g/cm3, E around 3 GPa, strength around 70 MPa); CCT Precision
    "Acrylic" property sheet (ASTM D638: tensile strength 8,800 psi = 61 MPa,
    tensile modulus 470,000 psi = 3.24 GPa, specific gravity 1.19). Long-term (creep)
    allowable stress of PMMA is far lower, about 10-15 MPa. Poisson's ratio 0.35-0.40
    (typical handbook range for PMMA).
al6061_t6:
  label: Aluminium 6061-T6
  density: 2700.0           # [kg/m^3]
  youngs_modulus: 68.9e+9   # [Pa]
  strength: 276.0e+6        # 0.2 % tensile yield strength (ultimate 310 MPa) [Pa]
  strength_kind: yield strength
  poisson_ratio: 0.33       # [-]
  source: >-
    ASM Aerospace Specification Metals / MatWeb "Aluminum 6061-T6; 6061-T651":
    density 2.70 g/cm3, modulus of elasticity 68.9 GPa, tensile yield 276 MPa,
    ultimate tensile 310 MPa, Poisson's ratio 0.33.
al6063_t6:
  label: Aluminium 6063-T6
  density: 2700.0           # [kg/m^3]
  youngs_modulus: 68.9e+9   # [Pa]
  strength: 214.0e+6        # 0.2 % tensile yield strength (ultimate 241 MPa) [Pa]
  strength_kind: yield strength
  poisson_ratio: 0.33       # [-]
  source: >-
    ASM Aerospace Specification Metals / MatWeb "Aluminum 6063-T6": density 2.70 g/cm3,
    modulus of elasticity 68.9 GPa, tensile yield 214 MPa, ultimate tensile 241 MPa,
    Poisson's ratio 0.33 (typical values; EN 755-2 guarantees at least 170 MPa proof
    strength for 6063 T6 extruded tube, 240 MPa for 6061 T6).

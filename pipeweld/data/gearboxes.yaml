# Gearbox catalogue for pipeweld.parts.gearboxes: planetary and strain-wave reducers. SI units.
#
# One entry per series; each size of the series lists its ratios with the output torques at
# that ratio. A gearbox is named "<prefix><size>-<ratio>", e.g. CSG-32-100 or PLE120-100.
#
#   kind: strain_wave or planetary.
#   efficiency: at rated torque and moderate input speed [-] (planetary: per stage count).
#   backlash_arcmin: lost motion / backlash at the output [arcmin] (strain wave: ~0).
#   sizes[].mass [kg], outer_diameter and length [m]: the gear unit's housing (for the
#     actuator's housing-inertia estimate).
#   sizes[].input_inertia: moment of inertia at the input shaft [kg m^2].
#   sizes[].motor_frames: the NEMA frames whose flange the size's input adapter takes.
#   sizes[].ratios: {ratio: [rated output torque, peak output torque]} [N m]. Rated: the
#     continuous (RMS) output torque; peak: the repeated peak (acceleration) torque.
#   price [USD]: list price of one unit where known (always an estimate); absent: unknown.
#   estimates: the fields whose values are estimates. Every value here was transcribed from
#     memory of the datasheets named, not re-read from them: check the datasheet before
#     ordering a part.
gearboxes:
  - series: Harmonic Drive CSG-2UH
    prefix: CSG-
    kind: strain_wave
    manufacturer: Harmonic Drive
    datasheet: Harmonic Drive "CSG-2UH / CSF-2UH units" catalogue (rated torque at 2000 rpm input, limit for repeated peak torque)
    backlash_arcmin: 0.0
    estimates: [mass, outer_diameter, length, input_inertia, efficiency, motor_frames, torques]
    sizes:
      - {size: "14", mass: 0.52, outer_diameter: 0.073, length: 0.041, input_inertia: 3.3e-6,
         efficiency: 0.70, motor_frames: [NEMA 17, NEMA 23],
         ratios: {50: [7.0, 23.0], 80: [10.0, 30.0], 100: [11.0, 36.0]}}
      - {size: "17", mass: 0.68, outer_diameter: 0.079, length: 0.045, input_inertia: 7.9e-6,
         efficiency: 0.70, motor_frames: [NEMA 17, NEMA 23],
         ratios: {50: [21.0, 44.0], 80: [29.0, 56.0], 100: [31.0, 70.0], 120: [31.0, 70.0]}}
      - {size: "20", mass: 0.98, outer_diameter: 0.093, length: 0.045, input_inertia: 1.93e-5,
         efficiency: 0.70, motor_frames: [NEMA 23],
         ratios: {50: [33.0, 73.0], 80: [44.0, 96.0], 100: [52.0, 107.0], 120: [52.0, 113.0],
                  160: [52.0, 120.0]}}
      - {size: "25", mass: 1.50, outer_diameter: 0.107, length: 0.051, input_inertia: 4.13e-5,
         efficiency: 0.70, motor_frames: [NEMA 23, NEMA 34],
         ratios: {50: [51.0, 127.0], 80: [82.0, 178.0], 100: [87.0, 204.0], 120: [87.0, 217.0],
                  160: [87.0, 229.0]}}
      - {size: "32", mass: 3.20, outer_diameter: 0.138, length: 0.062, input_inertia: 1.69e-4,
         efficiency: 0.70, motor_frames: [NEMA 34],
         ratios: {50: [99.0, 281.0], 80: [153.0, 395.0], 100: [178.0, 433.0], 120: [178.0, 459.0],
                  160: [178.0, 484.0]}}
      - {size: "40", mass: 5.00, outer_diameter: 0.160, length: 0.072, input_inertia: 4.5e-4,
         efficiency: 0.70, motor_frames: [NEMA 34],
         ratios: {50: [196.0, 519.0], 80: [302.0, 738.0], 100: [345.0, 841.0], 120: [382.0, 892.0],
                  160: [382.0, 892.0]}}
      - {size: "50", mass: 10.6, outer_diameter: 0.190, length: 0.090, input_inertia: 1.25e-3,
         efficiency: 0.70, motor_frames: [NEMA 34],
         ratios: {80: [569.0, 1400.0], 100: [617.0, 1577.0], 120: [681.0, 1649.0],
                  160: [760.0, 1749.0]}}
  - series: Neugart PLE
    prefix: PLE
    kind: planetary
    manufacturer: Neugart
    datasheet: Neugart "PLE Economy Line" catalogue (nominal output torque T2N, emergency stop torque T2Not as the peak, 1/2/3-stage efficiency 97/94/91 %)
    backlash_arcmin: 10.0
    estimates: [mass, outer_diameter, length, input_inertia, motor_frames, torques, backlash_arcmin]
    sizes:
      - {size: "60", mass: 1.3, outer_diameter: 0.060, length: 0.110, input_inertia: 1.0e-5,
         motor_frames: [NEMA 23],
         ratios: {10: [20.0, 40.0], 50: [20.0, 40.0], 100: [20.0, 40.0], 256: [20.0, 40.0]},
         efficiency_by_ratio: {10: 0.97, 50: 0.94, 100: 0.94, 256: 0.91}}
      - {size: "80", mass: 2.9, outer_diameter: 0.080, length: 0.140, input_inertia: 4.0e-5,
         motor_frames: [NEMA 23, NEMA 34],
         ratios: {10: [50.0, 100.0], 50: [60.0, 120.0], 100: [50.0, 100.0], 256: [60.0, 120.0]},
         efficiency_by_ratio: {10: 0.97, 50: 0.94, 100: 0.94, 256: 0.91}}
      - {size: "120", mass: 7.0, outer_diameter: 0.115, length: 0.190, input_inertia: 2.0e-4,
         motor_frames: [NEMA 34],
         ratios: {10: [120.0, 240.0], 50: [160.0, 320.0], 100: [120.0, 240.0], 256: [160.0, 320.0]},
         efficiency_by_ratio: {10: 0.97, 50: 0.94, 100: 0.94, 256: 0.91}}
      - {size: "160", mass: 16.0, outer_diameter: 0.160, length: 0.250, input_inertia: 8.0e-4,
         motor_frames: [NEMA 34],
         ratios: {10: [380.0, 760.0], 50: [450.0, 900.0], 100: [380.0, 760.0], 256: [450.0, 900.0]},
         efficiency_by_ratio: {10: 0.97, 50: 0.94, 100: 0.94, 256: 0.91}}
  - series: StepperOnline EG planetary
    prefix: EG
    kind: planetary
    manufacturer: StepperOnline (OMC Corporation)
    datasheet: StepperOnline EG23 / EG34 series planetary gearbox datasheets (e.g. EG23-G50-D10, EG34-G50-D14; rated and maximum permissible output torque, backlash <= 20 arcmin)
    backlash_arcmin: 20.0
    estimates: [mass, outer_diameter, length, input_inertia, efficiency, torques, price]
    sizes:
      - {size: "23", mass: 0.80, outer_diameter: 0.057, length: 0.090, input_inertia: 8.0e-6,
         motor_frames: [NEMA 23], price: 60.0,
         ratios: {10: [10.0, 20.0], 50: [20.0, 40.0], 100: [20.0, 40.0]},
         efficiency_by_ratio: {10: 0.90, 50: 0.80, 100: 0.80}}
      - {size: "34", mass: 2.40, outer_diameter: 0.086, length: 0.130, input_inertia: 3.0e-5,
         motor_frames: [NEMA 34], price: 110.0,
         ratios: {10: [40.0, 80.0], 50: [60.0, 120.0], 100: [60.0, 120.0]},
         efficiency_by_ratio: {10: 0.90, 50: 0.80, 100: 0.80}}

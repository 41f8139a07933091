# Stepper-motor catalogue for pipeweld.motors (2-phase hybrid, 1.8 deg/step). SI units.
#
# holding_torque: the nameplate holding torque (both phases at rated current), as listed in
#   the named vendor datasheet / product page.
# pullout_rpm, pullout_torque: the pull-out torque curve at the stated driver voltage
#   (rpm, N m). CAUTION: these points are a typical-shape estimate anchored at the holding
#   torque (about 85 % at low speed, falling to about 20 % at 1000 rpm); they were NOT
#   transcribed point by point from the vendor's curve. Transcribe the curve of the
#   datasheet named in `datasheet` before relying on a marginal selection.
# Above the last pullout_rpm point the motor is taken to have no torque.
motors:
  - name: NEMA17-59Ncm
    frame: NEMA 17
    manufacturer: StepperOnline (OMC Corporation)
    part_number: 17HS19-2004S1
    holding_torque: 0.59      # [N m]
    rated_current: 2.0        # [A/phase]
    mass: 0.40                # [kg]
    driver_voltage: 24.0      # [V] of the pull-out curve
    pullout_rpm: [0.0, 60.0, 150.0, 300.0, 600.0, 1000.0]
    pullout_torque: [0.50, 0.47, 0.42, 0.35, 0.24, 0.12]
    datasheet: StepperOnline 17HS19-2004S1 datasheet (42 x 48 mm, 59 Ncm, 2.0 A, 1.4 ohm)
  - name: NEMA23-1.26Nm
    frame: NEMA 23
    manufacturer: StepperOnline (OMC Corporation)
    part_number: 23HS22-2804S
    holding_torque: 1.26
    rated_current: 2.8
    mass: 0.70
    driver_voltage: 48.0
    pullout_rpm: [0.0, 60.0, 150.0, 300.0, 600.0, 1000.0]
    pullout_torque: [1.07, 1.01, 0.91, 0.76, 0.50, 0.25]
    datasheet: StepperOnline 23HS22-2804S datasheet (57 x 56 mm, 1.26 Nm, 2.8 A)
  - name: NEMA23-1.9Nm
    frame: NEMA 23
    manufacturer: StepperOnline (OMC Corporation)
    part_number: 23HS30-2804S
    holding_torque: 1.9
    rated_current: 2.8
    mass: 1.00
    driver_voltage: 48.0
    pullout_rpm: [0.0, 60.0, 150.0, 300.0, 600.0, 1000.0]
    pullout_torque: [1.62, 1.52, 1.37, 1.14, 0.76, 0.38]
    datasheet: StepperOnline 23HS30-2804S datasheet (57 x 76 mm, 1.9 Nm, 2.8 A)
  - name: NEMA23-3.0Nm
    frame: NEMA 23
    manufacturer: StepperOnline (OMC Corporation)
    part_number: 23HS45-4204S
    holding_torque: 3.0
    rated_current: 4.2
    mass: 1.40
    driver_voltage: 48.0
    pullout_rpm: [0.0, 60.0, 150.0, 300.0, 600.0, 1000.0]
    pullout_torque: [2.55, 2.40, 2.16, 1.80, 1.20, 0.60]
    datasheet: StepperOnline 23HS45-4204S datasheet (57 x 112 mm, 3.0 Nm, 4.2 A, 0.9 ohm)
  - name: NEMA34-12Nm
    frame: NEMA 34
    manufacturer: StepperOnline (OMC Corporation)
    part_number: 34HS59-5004S
    holding_torque: 12.0
    rated_current: 5.0
    mass: 5.00
    driver_voltage: 80.0
    pullout_rpm: [0.0, 60.0, 150.0, 300.0, 600.0, 1000.0]
    pullout_torque: [10.2, 9.6, 8.6, 7.2, 4.8, 2.4]
    datasheet: StepperOnline 34HS59-5004S datasheet (86 x 150 mm, 12 Nm, 5.0 A)

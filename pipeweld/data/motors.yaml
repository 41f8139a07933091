# Stepper-motor catalogue for pipeweld.motors (2-phase hybrid, 1.8 deg/step). SI units.
#
# holding_torque: nameplate holding torque at rated current, from the vendor datasheet named.
# pullout_rpm, pullout_torque: pull-out torque curve (rpm, N m) at driver_voltage.
#   pullout_source says where the points come from:
#   - "datasheet curve": points of the vendor's published pull-out curve (StepperOnline
#     <part>_Torque_Curve.pdf), as read off the curve image (about +-5 %). Below the lowest
#     published speed the lowest-speed value is repeated (conservative: the real low-speed
#     torque is higher); above the highest published speed the motor is taken to have none.
#   - "estimate": no curve available here; a typical shape anchored at the holding torque
#     (85 % at low speed falling to 20 % at 1000 rpm). Check the vendor curve before
#     relying on a selection that depends on it.
# mass: approximate, from the vendor pages [kg].
# rotor_inertia [kg m^2], body_length and body_width [m]: from the datasheet named (StepperOnline
#   lists rotor inertia in g cm^2: 1 g cm^2 = 1e-7 kg m^2), values from memory of those sheets.
# price [USD]: the vendor's list price (single unit, from memory), always an estimate.
# estimates: the fields of the entry that are estimates rather than datasheet values.
motors:
  - name: NEMA17-0.59Nm
    frame: NEMA 17
    manufacturer: StepperOnline (OMC Corporation)
    part_number: 17HS19-2004S1
    holding_torque: 0.59      # [N m]
    rated_current: 2.0        # [A/phase]
    mass: 0.40                # [kg]
    driver_voltage: 24.0      # [V]
    pullout_rpm: [0.0, 60.0, 150.0, 300.0, 600.0, 1000.0]
    pullout_torque: [0.50, 0.47, 0.42, 0.35, 0.24, 0.12]
    pullout_source: estimate
    rotor_inertia: 8.2e-06   # [kg m^2]
    body_length: 0.048      # [m], flange face to rear (with the encoder for -CL)
    body_width: 0.042       # [m], square flange
    price: 13.5            # [USD], list price of the motor alone
    estimates: [price]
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
    pullout_source: estimate
    rotor_inertia: 3e-05   # [kg m^2]
    body_length: 0.056      # [m], flange face to rear (with the encoder for -CL)
    body_width: 0.057       # [m], square flange
    price: 19            # [USD], list price of the motor alone
    estimates: [price, rotor_inertia]
    datasheet: StepperOnline 23HS22-2804S datasheet (57 x 56 mm, 1.26 Nm, 2.8 A, 0.9 ohm)
  - name: NEMA23-1.9Nm
    frame: NEMA 23
    manufacturer: StepperOnline (OMC Corporation)
    part_number: 23HS30-2804S
    holding_torque: 1.9
    rated_current: 2.8
    mass: 1.00
    driver_voltage: 48.0      # DM542T, 2.69 A RMS, 2000 microsteps
    pullout_rpm: [0.0, 300.0, 390.0, 510.0, 600.0]
    pullout_torque: [1.76, 1.76, 1.56, 1.28, 1.12]
    pullout_source: datasheet curve
    rotor_inertia: 4.4e-05   # [kg m^2]
    body_length: 0.076      # [m], flange face to rear (with the encoder for -CL)
    body_width: 0.057       # [m], square flange
    price: 24            # [USD], list price of the motor alone
    estimates: [price, rotor_inertia]
    datasheet: StepperOnline 23HS30-2804S datasheet and 23HS30-2804S_Torque_Curve.pdf (48 V)
  - name: NEMA23-3.0Nm
    frame: NEMA 23
    manufacturer: StepperOnline (OMC Corporation)
    part_number: 23HS45-4204S
    holding_torque: 3.0
    rated_current: 4.2
    mass: 1.40
    driver_voltage: 36.0      # 4.2 A, half step; the published curve ends at 420 rpm
    pullout_rpm: [0.0, 300.0, 360.0, 420.0]
    pullout_torque: [2.07, 2.07, 1.97, 1.84]
    pullout_source: datasheet curve
    rotor_inertia: 8e-05   # [kg m^2]
    body_length: 0.112      # [m], flange face to rear (with the encoder for -CL)
    body_width: 0.057       # [m], square flange
    price: 32            # [USD], list price of the motor alone
    estimates: [price, rotor_inertia]
    datasheet: StepperOnline 23HS45-4204S datasheet (57 x 112 mm, 3.0 Nm, 4.2 A, 0.88 ohm, 3.4 mH) and 23HS45-4204S_Torque_Curve.pdf (36 V)
  - name: NEMA34-9.0Nm-CL
    frame: NEMA 34
    manufacturer: StepperOnline (OMC Corporation)
    part_number: 34HE46-6004D-E1000
    holding_torque: 9.0
    rated_current: 6.0
    mass: 4.15
    driver_voltage: 48.0      # closed-loop driver CL86T, 6 A RMS, 2000 microsteps
    pullout_rpm: [0.0, 300.0, 450.0, 510.0, 600.0, 900.0]
    pullout_torque: [3.60, 3.60, 2.53, 2.24, 1.85, 1.15]
    pullout_source: datasheet curve
    rotor_inertia: 0.00027   # [kg m^2]
    body_length: 0.15      # [m], flange face to rear (with the encoder for -CL)
    body_width: 0.086       # [m], square flange
    price: 115            # [USD], list price of the motor alone
    estimates: [price, rotor_inertia, body_length]
    datasheet: StepperOnline 34HE46-6004D-E1000 datasheet (closed-loop, 9.0 Nm, 6.0 A, 0.45 ohm, 4.6 mH) and its torque curve with CL86T (48 V)
  - name: NEMA34-12Nm-CL
    frame: NEMA 34
    manufacturer: StepperOnline (OMC Corporation)
    part_number: 34HS59-6004D-E1000
    holding_torque: 12.0
    rated_current: 6.0
    mass: 5.5
    driver_voltage: 48.0
    pullout_rpm: [0.0, 60.0, 150.0, 300.0, 600.0, 1000.0]
    pullout_torque: [10.2, 9.6, 8.6, 7.2, 4.8, 2.4]
    pullout_source: estimate
    rotor_inertia: 0.0004   # [kg m^2]
    body_length: 0.182      # [m], flange face to rear (with the encoder for -CL)
    body_width: 0.086       # [m], square flange
    price: 140            # [USD], list price of the motor alone
    estimates: [price, rotor_inertia, body_length]
    datasheet: StepperOnline 34HS59-6004D-E1000 full datasheet (closed-loop, 12.0 Nm, 6.0 A, 0.53 ohm, 4.80 mH, 5.5 kg)

# A multi-pass 5G weld on the paper's pipe-welding robot (Emami, Khaleghian, Mahjoob): the
# robot and the pipe of paper.yaml (1.0 m outer diameter, unchanged below), plus a weld
# procedure (the `procedure:` section at the end): a mechanised GMAW girth weld of a
# 12.7 mm wall, five passes (root, hot, two fills, cap), each welded double-up.
# SI units throughout (°C for the interpass temperature only).
# World frame: x horizontal from the plinth axis toward the pipe, z up from the floor,
# the arm moves in the x-z plane, joint axes along -y.
robot:
  link_lengths: [3.22, 2.99, 2.76, 2.53, 2.30]  # L2..L6, paper Table 2 [m]
  width: 0.030              # link section in the arm plane, paper Sec. 4 [m]
  thickness: 0.004          # link section along the joint axes, paper Sec. 4 [m]
  density: 1190.0           # Plexiglas, 1.19 g/cm^3, paper Sec. 4 [kg/m^3]
  torch_mass: 0.0           # payload at the electrode tip; the paper has none [kg]
  # catalogue profiles of links 2..6, names in robot_description/config/profiles.yaml, e.g.
  # [al6061_t6_rect_100x50x4, ...]; [] = the paper's solid width x thickness bar of density
  # and structure.material. A profile's own material sets its link's density, E and strength;
  # width x thickness is then the envelope the layers are stacked and cleared at (each
  # profile must fit in it).
  profiles: []              # link profiles of links 2..6, names of config/profiles.yaml; [] = solid [-]
  joint_limit: 12.566370614359172  # revolute limit +-4 pi; the weld winds joints past +-180 deg [rad]
  velocity_limit: 1.0       # revolute joint speed limit written to the URDF [rad/s]
  effort_limit: 2000.0      # revolute joint torque limit written to the URDF [N m]
  plinth_travel: [0.0, 10.0]  # range of the prismatic plinth joint q1 [m]
  plinth_velocity_limit: 0.1  # plinth joint speed limit written to the URDF [m/s]
  plinth_effort_limit: 5000.0  # plinth joint force limit written to the URDF [N]
  actuators: []             # q1..q6 actuator mounted, "<motor>" or "<motor>+<gearbox>" of pipeweld/data/motors.yaml
                            # and gearboxes.yaml, e.g. NEMA34-9.0Nm-CL+CSG-32-100; "" = none at that joint,
                            # [] = none at all (the paper's model carries no motors). A gearbox's ratio and
                            # efficiency replace motors.gear_ratios/efficiencies at its joint [-]
pipe:
  diameter: 1.0             # outer diameter, paper Sec. 4 [m]
  centre_height: 3.45       # pipe axis above the floor = L1, the plinth setting, paper Sec. 4 [m]
  distance: 3.0             # plinth axis to pipe axis; NOT in the paper, this project's choice.
                            # It must exceed R + standoff + L6 = 2.805 m or link 6 sweeps
                            # through the plinth column [m]
  length: 2.0               # length of the pipe body drawn along its axis [m]
weld:
  travel_speed: 0.005       # electrode tip speed along the seam, 300 mm/min [m/s]
  standoff: 0.005           # electrode tip to pipe surface [m]
  ramp_time: 2.0            # C2 smooth start and stop ramps [s]
  start_angle: 0.0          # seam angle of the start: far side of the pipe, facing away from the plinth [rad]
  direction: ccw            # ccw: the seam angle increases (over the top first, seen from -y)
  overlap: 0.0              # weld past 360 deg by this angle [rad]
  dt: 0.1                   # trajectory sample period [s]
  max_samples: 1000000      # refuse a job of more trajectory samples (the paper's has 6368) [-]
  max_angle_step: 0.03490658503988659  # largest seam-angle step per sample, travel_speed * dt / seam radius, 2 deg [rad]
planner:
  clearance_margin: 0.05    # min surface distance of links 2..5 to the pipe [m]
  floor_margin: 0.05        # min height of every link's lowest point above the floor [m]
  plinth_margin: 0.05       # min surface distance of a body to the plinth column, when it shares their plane [m]
  sample_spacing: 0.008726646259971648  # seam-angle spacing of the planner samples, 0.5 deg [rad]
  grid_step: 0.06981317007977318        # grid step of the free link angles in the search, 4 deg [rad]
  elbow: auto               # 3R elbow branch of joints 4..6: auto, up or down
  clearance_target: 0.6     # the search penalises poses closer than this to any obstacle [m]
  min_elbow_sine: 0.05      # smallest |sin theta5|: keeps the 3R elbow off its singularity [-]
  max_joint_rate: 2.0       # largest |dq/dphi| of joints 2..6: 1 deg per 0.5 deg of seam (0.02 rad/s at the weld speed) [rad/rad]
  knot_spacing: 0.3490658503988659  # seam-angle knot spacing of the smoothing splines, 20 deg [rad]
  objective: torque         # torque: least peak |tau2|, then least peak weighted effort; weighted: the latter alone; clearance: keep away from obstacles
  effort_weights: []        # weights of joints 2..6 in the torque objective; [] = link-root section moduli [-]
  link_margin: 0.01         # min surface distance between links that share a plane [m]
  torch_margin: 0.005       # min surface distance of the torch body to the pipe and to links in its plane [m]
construction:
  kind: stacked             # stacked: link k+1 beside link k along the joint axis; coplanar: one plane [-]
  gap: 0.006                # axial gap between neighbouring link layers [m]
  side: "+y"                # world direction in which each next link is mounted [-]
  column: auto              # plinth column behind link 2 or in_plane with the links; auto: behind when stacked [-]
torch:
  length: 0.25              # torch body along link 6, nozzle to its back (an estimate of a MIG torch neck) [m]
  radius: 0.015             # torch body (nozzle) radius (an estimate) [m]
  stickout: 0.015           # electrode extension from the nozzle to the tip (typical 10-20 mm) [m]
motors:
  gear_ratios: [1.0, 100.0, 100.0, 100.0, 50.0, 50.0]  # motor turns per joint turn q1..q6; q1: per screw turn [-]
  efficiencies: [0.9, 0.7, 0.7, 0.7, 0.7, 0.7]  # gearbox efficiency q1..q6 (planetary/harmonic ~0.7) [-]
  screw_lead: 0.005         # q1 ball screw: carriage travel per screw turn [m]
  screw_efficiency: 0.9     # q1 ball screw efficiency (trapezoidal screw ~0.4) [-]
  safety_factor: 2.0        # motor torque available / required [-]
  include_masses: true      # pipeweld weld mounts the motors it chose (robot.actuators empty) and checks them again [-]
  inertia_ratio_limit: 10.0  # largest load-to-rotor inertia ratio J_joint / (G^2 J_rotor); Oriental Motor's rule for steppers [-]
structure:
  material: pmma            # material of links without a profile, key of pipeweld/data/materials.yaml (pmma, al6061_t6, al6063_t6)
  deflection_limit: 0.0     # max arm tip deflection; 0 means weld.standoff [m]
  target_factor: 2.0        # safety factor the suggested link width aims at [-]
  buckling_factor: 2.0      # least lateral-torsional and Euler buckling factor a design needs (>= 2) [-]
  deflection_fraction: 0.2  # varying tip deflection normal to the pipe <= this x weld.standoff [-]
  stations: 41              # evaluation stations along each link [-]
verify:
  enabled: true             # pipeweld weld simulates the weld through the forward dynamics (ABA, RK4)
  law: computed_torque      # torque law: computed_torque, computed_torque_pid, feedforward_pd or open_loop
  dt: 0.01                  # RK4 integration step [s]
  max_steps: 2000000        # refuse a verification run of more RK4 steps (the paper's has 63660) [-]
  natural_frequency: 10.0   # wn of every joint's error dynamics, Kp = wn^2 (PID: a third pole at -wn) [rad/s]
  damping_ratio: 1.0        # zeta of the error dynamics, Kd = 2 zeta wn; 1 = critically damped [-]
  torque_limit: 0.0         # saturation of the revolute joint torques, 0 = none [N m]
  force_limit: 0.0          # saturation of the plinth force, 0 = none [N]
  noise_std: 0.0            # joint position sensor noise std, q1 in m, q2..q6 in rad [m, rad]
  noise_rate_std: 0.0       # joint velocity sensor noise std [m/s, rad/s]
  seed: 0                   # seed of the sensor noise [-]
  open_loop: true           # also run the plan's feed-forward torques without feedback, to report the drift
  payload_error: 0.0        # what-if: extra tip payload of the simulated arm that the controller does not know [kg]
export:
  rate: 250.0               # controller rate of ros/joint_states.csv and the bag's /joint_states [Hz]
  waypoint_step: 0.1        # time between the JointTrajectory points of the bag and the YAML [s]
cycle:                      # pipeweld cycle: park -> approach -> touch down -> weld -> lift off -> unwind -> park
  park: []                  # park pose q1..q6 [m, rad]; [] = derived: the torch park_lift off the first arc's end (a procedure's cycle reaches each arc at its end)
  park_lift: 1.0            # with park: [], the park pose's torch this far off the first arc's end, along its normal [m]
  lift: 0.03                # torch off the seam start/end, normal to it, in approach and unwind [m]
  park_dwell: 1.0           # time at the park pose before the approach [s]
  pre_flow: 0.5             # dwell on the seam after touch-down, before the arc (gas pre-flow) [s]
  post_flow: 1.0            # dwell on the seam after the arc, before lift-off (gas post-flow) [s]
  touch_speed: 0.01         # peak tip speed of touch-down and lift-off (quintic, rest to rest) [m/s]
  velocity_limits: [0.05, 0.5, 0.5, 0.5, 0.5, 0.5]      # joint speed limits of the moves, q1 [m/s], q2..q6 [rad/s]
  acceleration_limits: [0.05, 0.2, 0.2, 0.2, 0.5, 0.5]  # joint acceleration limits, q1 [m/s^2], q2..q6 [rad/s^2]
  effort_limits: [5000.0, 2000.0, 2000.0, 2000.0, 2000.0, 2000.0]  # effort limits (RNEA), q1 [N], q2..q6 [N m]
  ramp_time: 0.3            # TOPP-RA moves: acceleration ramps from 0 over this at each end (C2 joins) [s]
  check_spacing: 0.005      # largest move of any arm point between two clearance-checked samples [m]
job:
  max_memory: 4.0e9         # refuse a job whose estimated peak memory is above this (pipeweld.config.workload) [B]
design:
  max_rounds: 10            # most rounds of pipeweld design's fixed-point sizing loop [-]
  objective: mass           # mass: the lightest parts; price: the cheapest, where every candidate has a list price (estimates) [-]
  scale_lengths: false      # also scale L2..L6, keeping their ratios, to the lightest arm that works (--scale-lengths) [-]
  length_scale_range: [0.1, 1.0]  # smallest and largest factor on L2..L6 the length search tries [-]
  scale_tolerance: 0.01     # the length search stops when the factor is known within this [-]
# ---------------------------------------------------------------------------------------
# The weld procedure. THESE ARE TYPICAL EXAMPLE VALUES, NOT A QUALIFIED WPS: a real
# procedure is qualified by test welds (API 1104 section 5 for pipelines, ASME IX or
# EN ISO 15614-1), and its ranges are those the qualification records.
# Sources of the typical values:
# - heat input Q = k U I / v with k = 0.8 for GMAW (MAG) per EN 1011-1 (SSAB, "Heat
#   input", the thermal efficiency table; weldinginspections.net, "Heat input calculation":
#   EN 1011-1 heat input = arc energy x k, ASME IX QW-409.1 arc energy without k);
# - carbon-steel pipe GMAW: the root with 0.035 in (0.9 mm) ER70S-6 wire in (modified)
#   short-circuit transfer, fill and cap in pulsed GMAW, the current lowered slightly on
#   the cap (LWTech, "Welding Pipe with GMAW and FCAW"); a GMAW root of 0.035 in ER70S-6
#   at 18.2 V, 225 in/min (5.7 m/min) wire feed and about 125 A (weld.com, "MIG Welding
#   Pipe: Welding the Root Pass"); modified short-circuit roots at 6 to 12 in/min
#   (150-300 mm/min) travel (Miller, "New GMAW Options Offer Increased Productivity for
#   Pipe Fab Shops");
# - the narrow groove of mechanised pipeline welding (CRC-Evans' system: a narrow gap
#   bevel to cut the weld volume; root, hot, fill and cap passes; history page at
#   loan555.com/Accessories/Welders-Caps) and interpass temperatures of 200-250 °C
#   (Rigzone, "What are the key steps in pipeline welding operations").
# The groove here is a single V of 10 deg per side with a 1.3 mm land and a 1.0 mm gap
# (the V-part of a narrow mechanised bevel, simplified to one angle), so that every layer
# is one bead (the planar arm cannot lay beads side by side). The bead areas
# eta * WFS * pi d^2 / 4 / v (root 7.9, hot 7.4, fills 10.6 and 8.4, cap 11.1 mm^2)
# fill the 35.6 mm^2 groove and its 8.0 mm^2 cap reinforcement (104 %); the last fill
# ends 0.2 mm below the surface. Heat inputs 0.31-0.54 kJ/mm. Passes weld uphill,
# double-up from the bottom (mainline pipeline systems often weld downhill instead), the
# starts staggered by half an hour between layers. Sectors: 4:30-7:30 overhead, 1:30-4:30
# (and 7:30-10:30) vertical, 10:30-1:30 flat; clock positions as seen along +y (plinth on
# the left, 3 o'clock on the far side), docs/configuration.md "The weld procedure".
procedure:
  name: WPS-5G-GMAW-EXAMPLE # not a qualified WPS [-]
  process: GMAW             # gas metal arc welding, k = 0.8 (EN 1011-1) [-]
  heat_input_range: [0.25e6, 1.0e6]  # 0.25-1.0 kJ/mm, the example's "qualified" range [J/m]
  travel_speed_range: [0.003, 0.010] # 180-600 mm/min [m/s]
  blend_angle: 0.0873       # 5 deg of seam angle per change of setpoints [rad]
  interpass_wait: 120.0     # between passes: cleaning, and cooling toward the interpass limit [s]
  interpass_temperature_max: 250.0   # recorded in the WPS, not simulated [°C]
  max_bead_width: 0.012     # widest single stringer bead without weaving [m]
  joint:
    wall_thickness: 0.0127  # 1/2 in wall [m]
    bevel_angle: 0.1745     # 10.0 deg per side, 20 deg included [rad]
    root_face: 0.0013       # land [m]
    root_gap: 0.0010        # root opening [m]
    cap_reinforcement: 0.0015  # cap crown above the pipe surface [m]
    cap_overhang: 0.0015    # cap past each groove edge [m]
  wire:
    diameter: 0.0009        # 0.035 in ER70S-6 [m]
    deposition_efficiency: 0.97  # solid wire GMAW, little spatter [-]
    density: 7850.0         # steel [kg/m^3]
  passes:
    # setpoints per sector: current [A], voltage [V], wire_feed_speed [m/s], travel_speed [m/s]
    - name: root            # modified short circuit, 3.6-4.0 m/min wire, 270-300 mm/min [-]
      kind: root            # [-]
      direction: double-up  # half A 6 -> 3 -> 12, half B 6 -> 9 -> 12 [-]
      start_clock: 6.0      # [h]
      tie_in: 0.0349        # 2 deg, 17 mm onto each crater of half A [rad]
      sectors:              # in travel order of half A [-]
        - {from_clock: 6.0, to_clock: 4.5, current: 115.0, voltage: 17.5, wire_feed_speed: 0.063, travel_speed: 0.0045}
        - {from_clock: 4.5, to_clock: 1.5, current: 110.0, voltage: 17.5, wire_feed_speed: 0.060, travel_speed: 0.0050}
        - {from_clock: 1.5, to_clock: 0.0, current: 120.0, voltage: 18.0, wire_feed_speed: 0.066, travel_speed: 0.0050}
    - name: hot             # pulsed, 5.0-5.4 m/min wire, 420-450 mm/min [-]
      kind: hot             # [-]
      direction: double-up  # [-]
      start_clock: 6.5      # staggered half an hour past the root's start [h]
      tie_in: 0.0349        # [rad]
      sectors:              # [-]
        - {from_clock: 6.5, to_clock: 4.5, current: 150.0, voltage: 20.5, wire_feed_speed: 0.087, travel_speed: 0.0070}
        - {from_clock: 4.5, to_clock: 1.5, current: 145.0, voltage: 20.0, wire_feed_speed: 0.083, travel_speed: 0.0070}
        - {from_clock: 1.5, to_clock: 0.5, current: 155.0, voltage: 21.0, wire_feed_speed: 0.090, travel_speed: 0.0075}
    - name: fill 1          # pulsed, 5.4-6.0 m/min wire, 318-342 mm/min [-]
      kind: fill            # [-]
      direction: double-up  # [-]
      start_clock: 5.5      # [h]
      tie_in: 0.0349        # [rad]
      sectors:              # [-]
        - {from_clock: 5.5, to_clock: 4.5, current: 160.0, voltage: 21.0, wire_feed_speed: 0.093, travel_speed: 0.0053}
        - {from_clock: 4.5, to_clock: 1.5, current: 155.0, voltage: 20.5, wire_feed_speed: 0.090, travel_speed: 0.0053}
        - {from_clock: 1.5, to_clock: 11.5, current: 170.0, voltage: 22.0, wire_feed_speed: 0.100, travel_speed: 0.0057}
    - name: fill 2          # pulsed, 5.2-5.8 m/min wire, 390-408 mm/min: ends just below the surface [-]
      kind: fill            # [-]
      direction: double-up  # [-]
      start_clock: 6.5      # [h]
      tie_in: 0.0349        # [rad]
      sectors:              # [-]
        - {from_clock: 6.5, to_clock: 4.5, current: 155.0, voltage: 20.5, wire_feed_speed: 0.090, travel_speed: 0.0065}
        - {from_clock: 4.5, to_clock: 1.5, current: 150.0, voltage: 20.0, wire_feed_speed: 0.087, travel_speed: 0.0065}
        - {from_clock: 1.5, to_clock: 0.5, current: 165.0, voltage: 21.5, wire_feed_speed: 0.097, travel_speed: 0.0068}
    - name: cap             # pulsed, current a little lower, 4.4-4.8 m/min wire, 252-258 mm/min [-]
      kind: cap             # [-]
      direction: double-up  # [-]
      start_clock: 6.0      # [h]
      tie_in: 0.0349        # [rad]
      sectors:              # [-]
        - {from_clock: 6.0, to_clock: 4.5, current: 140.0, voltage: 19.5, wire_feed_speed: 0.077, travel_speed: 0.0042}
        - {from_clock: 4.5, to_clock: 1.5, current: 135.0, voltage: 19.0, wire_feed_speed: 0.073, travel_speed: 0.0042}
        - {from_clock: 1.5, to_clock: 0.0, current: 145.0, voltage: 20.0, wire_feed_speed: 0.080, travel_speed: 0.0043}

format: 1
name: hebi-x
description: >-
  HEBI Robotics X-series actuators, links, brackets and an end effector. Figures are
  the published ones (sources below); where HEBI publishes none the value is an
  estimate and says so. Link `extension` and `twist` have the meaning of HEBI's HRDF
  format (HebiRobotics/hebi-hrdf): the output interface sits `extension` along the
  link's x axis from the input, the tube `edge_to_center` above both faces, and the
  output is turned by `twist` about the link's x axis.
sources:
  - "masses and peak torques: hebi_description, urdf/kits/actuator.xacro"
  - "continuous torque: the model number (X5-4: 4, X5-9: 9, X8-3: 3, X8-9: 9, X8-16: 16 N m); X5-1 about 1.3 N m; Whitman & Choset use 9 N m as the X5-9's max continuous output"
  - "speeds: HEBI X-series datasheets (X5-1 9.4, X5-4 3.4, X5-9 1.5 rad/s); X8 speeds from the X8 datasheets"
  - "output offset along the axis: 0.031 m (X5), 0.045 m (X8); housing 110 x 73 x 31 mm (X5), 110 x 73 x 45 mm (X8)"
  - "link mass: about 0.4 kg/m x (extension + 0.03 m) + 0.26 kg; brackets 0.100 kg (light), 0.215 kg (heavy)"
  - "link edge_to_center: hebi_description link.xacro (output flange at z = edge_to_center * (1 + cos(twist)))"
modules:
  - {name: X5-1,  type: actuator, mass: 0.315, peak_torque: 2.5, continuous_torque: 1.3, max_speed: 9.4,
     offset: 0.031, housing: [0.110, 0.073, 0.031]}
  - {name: X5-4,  type: actuator, mass: 0.335, peak_torque: 7.0, continuous_torque: 4.0, max_speed: 3.4,
     offset: 0.031, housing: [0.110, 0.073, 0.031]}
  - {name: X5-9,  type: actuator, mass: 0.360, peak_torque: 13.0, continuous_torque: 9.0, max_speed: 1.5,
     offset: 0.031, housing: [0.110, 0.073, 0.031]}
  - {name: X8-3,  type: actuator, mass: 0.460, peak_torque: 7.0, continuous_torque: 3.0, max_speed: 8.8,
     offset: 0.045, housing: [0.110, 0.073, 0.045], note: "speed estimated from the X8-3 datasheet"}
  - {name: X8-9,  type: actuator, mass: 0.480, peak_torque: 20.0, continuous_torque: 9.0, max_speed: 3.2,
     offset: 0.045, housing: [0.110, 0.073, 0.045], note: "speed estimated from the X8-9 datasheet"}
  - {name: X8-16, type: actuator, mass: 0.500, peak_torque: 38.0, continuous_torque: 16.0, max_speed: 1.6,
     offset: 0.045, housing: [0.110, 0.073, 0.045], note: "speed estimated from the X8-16 datasheet"}
  - name: link
    type: link
    mass_base: 0.26
    mass_per_length: 0.4
    mass_length_offset: 0.03
    edge_to_center: 0.0225
    twist: {min: -3.141592653589793, max: 3.141592653589793}
  # A right-angle bracket: the next axis is turned 90 degrees about y, 0.04 m out.
  - {name: light-bracket, type: bracket, mass: 0.100, xyz: [0.0, 0.0, 0.04], rpy_deg: [0, -90, 0],
     note: "geometry estimated; mass published"}
  - {name: heavy-bracket, type: bracket, mass: 0.215, xyz: [0.0, 0.0, 0.05], rpy_deg: [0, -90, 0],
     note: "geometry estimated; mass published"}
  # A plain tool plate; its frame is the tool frame, z is the tip axis.
  - {name: end-effector, type: end-effector, mass: 0.05, xyz: [0.0, 0.0, 0.03],
     note: "estimate: a light plate or gripper adapter"}

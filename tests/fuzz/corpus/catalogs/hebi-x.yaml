format: 1
name: hebi-x
description: >-
  HEBI Robotics X-series actuators, links, brackets and end effectors, with HEBI's own
  figures: every kinematic and mass figure below is what HEBI's robot-model API
  (libhebi, as shipped in hebi-py 2.16.1 from PyPI) computes for the same HRDF
  element, which HEBI's hebi_description (urdf/components/*.xacro) agrees with except
  where a note says otherwise. Names of brackets and HRDF types are HEBI's
  (HebiRobotics/hebi-hrdf FORMAT.md, version 1.6.0). Link `extension` and `twist` have
  the HRDF meaning: the output interface sits `extension` from the input, and is turned
  by `twist`.
sources:
  - "API: hebi-py 2.16.1 (PyPI), hebi.robot_model.import_from_hrdf + get_end_effector / masses, measured per element"
  - "X: HebiRobotics/hebi_description urdf/components/actuator.xacro, link.xacro, bracket.xacro, output.xacro"
  - "F: HebiRobotics/hebi-hrdf FORMAT.md 1.6.0 (element and type names, interface types)"
  - "continuous torque: the model number (X5-4: 4, X5-9: 9, X8-3: 3, X8-9: 9, X8-16: 16 N m); X5-1 about 1.3 N m (an estimate); Whitman & Choset use 9 N m for the X5-9"
modules:
  # interfaces (F): what a module's input and output mount to. Neighbours fit when their
  # types agree and their polarities (A, B) differ; `any` fits everything, `none`
  # nothing (the end of the arm). So an actuator is followed by one link or bracket (or
  # the parallel gripper), and a link or bracket by an actuator or the tool plate.
  # Actuators. offset: the output interface above the input along z (API; the xacros
  # say 0.031 and 0.045). mass, peak torque (URDF effort in X), speed (X velocity_limit),
  # COM and inertia about the COM in the input frame (X). box: the housing drawn in
  # pictures, size and centre: an estimate from HEBI's datasheet outline (110 x 73 mm).
  # max_acceleration (rad/s^2, for the trajectory's timing): an estimate; HEBI publishes none.
  - {name: X5-1,  type: actuator, hrdf: X5-1, interfaces: {input: X-AH-A, output: X-AO-A},
     mass: 0.315, peak_torque: 2.5, continuous_torque: 1.3, max_speed: 9.425,
     max_acceleration: 20, offset: 0.03105, com: [-0.0142, -0.0031, 0.0165],
     inertia: [0.00015, 0.000255, 0.000350, 0.0000341, 0.0000118, 0.00000229],
     box: {size: [0.110, 0.073, 0.03105], center: [-0.0185, 0.0, 0.015525]}}
  - {name: X5-4,  type: actuator, hrdf: X5-4, interfaces: {input: X-AH-A, output: X-AO-A},
     mass: 0.335, peak_torque: 7.0, continuous_torque: 4.0, max_speed: 3.351,
     max_acceleration: 10, offset: 0.03105, com: [-0.0142, -0.0031, 0.0165],
     inertia: [0.00015, 0.000255, 0.000350, 0.0000341, 0.0000118, 0.00000229],
     box: {size: [0.110, 0.073, 0.03105], center: [-0.0185, 0.0, 0.015525]}}
  - {name: X5-9,  type: actuator, hrdf: X5-9, interfaces: {input: X-AH-A, output: X-AO-A},
     mass: 0.360, peak_torque: 13.0, continuous_torque: 9.0, max_speed: 1.466,
     max_acceleration: 5, offset: 0.03105, com: [-0.0142, -0.0031, 0.0165],
     inertia: [0.00015, 0.000255, 0.000350, 0.0000341, 0.0000118, 0.00000229],
     box: {size: [0.110, 0.073, 0.03105], center: [-0.0185, 0.0, 0.015525]}}
  - {name: X8-3,  type: actuator, hrdf: X8-3, interfaces: {input: X-AH-A, output: X-AO-A},
     mass: 0.460, peak_torque: 7.0, continuous_torque: 3.0, max_speed: 8.796,
     max_acceleration: 20, offset: 0.0451, com: [-0.0145, -0.0031, 0.0242],
     inertia: [0.000246, 0.000380, 0.000463, 0.0000444, 0.0000266, 0.00000422],
     box: {size: [0.110, 0.073, 0.0451], center: [-0.0185, 0.0, 0.02255]}}
  - {name: X8-9,  type: actuator, hrdf: X8-9, interfaces: {input: X-AH-A, output: X-AO-A},
     mass: 0.480, peak_torque: 20.0, continuous_torque: 9.0, max_speed: 3.142,
     max_acceleration: 10, offset: 0.0451, com: [-0.0145, -0.0031, 0.0242],
     inertia: [0.000246, 0.000380, 0.000463, 0.0000444, 0.0000266, 0.00000422],
     box: {size: [0.110, 0.073, 0.0451], center: [-0.0185, 0.0, 0.02255]}}
  - {name: X8-16, type: actuator, hrdf: X8-16, interfaces: {input: X-AH-A, output: X-AO-A},
     mass: 0.500, peak_torque: 38.0, continuous_torque: 16.0, max_speed: 1.571,
     max_acceleration: 5, offset: 0.0451, com: [-0.0145, -0.0031, 0.0242],
     inertia: [0.000246, 0.000380, 0.000463, 0.0000444, 0.0000266, 0.00000422],
     box: {size: [0.110, 0.073, 0.0451], center: [-0.0185, 0.0, 0.02255]}}
  # Links (HRDF type X5, fits X5 and X8). input/output: right-angle or inline
  # interfaces (F). edge_to_center 0.02 (X, API). mass = mass_base + mass_per_length *
  # extension (API: 0.199 kg plus 0.013 for each inline end; X says
  # 0.4 (extension + 0.03) + 0.26). tube_radius 0.016 (X), for pictures.
  - {name: link, type: link, hrdf: X5, interfaces: {input: X-AO-B, output: X-AH-B},
     input: right-angle, output: right-angle, edge_to_center: 0.02,
     mass_base: 0.199, mass_per_length: 0.4, tube_radius: 0.016, twist: {min: -3.141592653589793, max: 3.141592653589793}}
  - {name: link-inline-output, type: link, hrdf: X5, interfaces: {input: X-AO-B, output: X-AH-B},
     input: right-angle, output: inline, edge_to_center: 0.02,
     mass_base: 0.212, mass_per_length: 0.4, tube_radius: 0.016, twist: {min: -3.141592653589793, max: 3.141592653589793}}
  - {name: link-inline-input, type: link, hrdf: X5, interfaces: {input: X-AO-B, output: X-AH-B},
     input: inline, output: right-angle, edge_to_center: 0.02,
     mass_base: 0.214, mass_per_length: 0.4, tube_radius: 0.016, twist: {min: -3.141592653589793, max: 3.141592653589793}}
  - {name: link-inline, type: link, hrdf: X5, interfaces: {input: X-AO-B, output: X-AH-B},
     input: inline, output: inline, edge_to_center: 0.02,
     mass_base: 0.227, mass_per_length: 0.4, tube_radius: 0.016, twist: {min: -3.141592653589793, max: 3.141592653589793}}
  # Brackets: the output interface (X output.xacro, API), mass (X, API), COM (X);
  # box: the plate drawn, an estimate from the outline in X.
  # Inertia: X models each as a sphere, 0.4 m (0.06 m)^2.
  - {name: X5LightLeft, type: bracket, hrdf: X5LightLeft, interfaces: {input: X-AO-B, output: X-AH-B},
     mass: 0.100, xyz: [0, 0.043, 0.04], rpy_deg: [-90, 0, 0],
     com: [0, 0.0215, 0.02], inertia: [0.000144, 0.000144, 0.000144, 0, 0, 0],
     box: {size: [0.04, 0.043, 0.06], center: [0, 0.0215, 0.03]}}
  - {name: X5LightRight, type: bracket, hrdf: X5LightRight, interfaces: {input: X-AO-B, output: X-AH-B},
     mass: 0.100, xyz: [0, -0.043, 0.04], rpy_deg: [90, 0, 0],
     com: [0, -0.0215, 0.02], inertia: [0.000144, 0.000144, 0.000144, 0, 0, 0],
     box: {size: [0.04, 0.043, 0.06], center: [0, -0.0215, 0.03]}}
  - {name: X5HeavyLeftInside, type: bracket, hrdf: X5HeavyLeftInside, interfaces: {input: X-AO-B, output: X-AH-B},
     mass: 0.215, xyz: [0, -0.0225, 0.055],
     rpy_deg: [-90, 0, 0], com: [0, -0.01125, 0.0275], inertia: [0.0003096, 0.0003096, 0.0003096, 0, 0, 0],
     box: {size: [0.05, 0.0225, 0.075], center: [0, -0.01125, 0.0375]}}
  - {name: X5HeavyLeftOutside, type: bracket, hrdf: X5HeavyLeftOutside, interfaces: {input: X-AO-B, output: X-AH-B},
     mass: 0.215, xyz: [0, 0.0375, 0.055],
     rpy_deg: [-90, 0, 0], com: [0, 0.01875, 0.0275], inertia: [0.0003096, 0.0003096, 0.0003096, 0, 0, 0],
     box: {size: [0.05, 0.0375, 0.075], center: [0, 0.01875, 0.0375]}}
  - {name: X5HeavyRightInside, type: bracket, hrdf: X5HeavyRightInside, interfaces: {input: X-AO-B, output: X-AH-B},
     mass: 0.215, xyz: [0, 0.0225, 0.055],
     rpy_deg: [90, 0, 0], com: [0, 0.01125, 0.0275], inertia: [0.0003096, 0.0003096, 0.0003096, 0, 0, 0],
     box: {size: [0.05, 0.0225, 0.075], center: [0, 0.01125, 0.0375]}}
  - {name: X5HeavyRightOutside, type: bracket, hrdf: X5HeavyRightOutside, interfaces: {input: X-AO-B, output: X-AH-B},
     mass: 0.215, xyz: [0, -0.0375, 0.055],
     rpy_deg: [90, 0, 0], com: [0, -0.01875, 0.0275], inertia: [0.0003096, 0.0003096, 0.0003096, 0, 0, 0],
     box: {size: [0.05, 0.0375, 0.075], center: [0, -0.01875, 0.0375]}}
  # End effectors. end-effector: a tool plate (HRDF Custom; mass, COM and length are
  # an estimate of a light plate or adapter). parallel-gripper: HEBI's X5 parallel
  # gripper (HRDF X5Parallel; tool point 0.095 m out and 0.2464 kg from the API).
  - {name: end-effector, type: end-effector, hrdf: Custom, interfaces: {input: any, output: none},
     mass: 0.05, xyz: [0.0, 0.0, 0.03], com: [0, 0, 0.015],
     box: {size: [0.05, 0.05, 0.03], center: [0, 0, 0.015]},
     note: "estimate: a light plate or gripper adapter"}
  - {name: parallel-gripper, type: end-effector, hrdf: X5Parallel, interfaces: {input: X-AO-B, output: none},
     mass: 0.2464, xyz: [0.0, 0.0, 0.095],
     com: [0, 0, 0.0475], box: {size: [0.06, 0.09, 0.095], center: [0, 0, 0.0475]},
     note: "COM and box: estimates; tool point and mass: API"}

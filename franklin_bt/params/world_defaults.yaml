# Defaults of the world format, version 1 (docs/world-format.md). They belong to
# the format, not to a user's config: the same world file must give the same run everywhere.
garage:
  outer_width: {value: 0.585, unit: m,
      why: "two A3 document boxes side by side, entrance side: the garage's size in the lab"}
  outer_depth: {value: 0.50, unit: m, why: "the garage's depth, entrance to back wall, outside"}
  wall_thickness: {value: 0.05, unit: m, why: "cardboard walls of the document boxes"}
  height: {value: 0.35, unit: m,
      why: "the garage walls: as tall as the boxes, taller than the camera"}
  pillar_depth: {value: 0.05, unit: m,
      why: "the violet front faces of the side walls, as deep as the walls are thick"}
obstacle:
  radius: {value: 0.0265, unit: m, why: "the obstacle cylinders' radius"}
  height: {value: 0.35, unit: m, why: "the obstacle cylinders: as tall as the garage"}
sensors:
  depth_model: {value: d435, unit: name,
      why: "d435: the stereo model of simulator.yaml's depth_camera section (docs/depth-camera.md);
      ideal: the true depth plus depth_noise and depth_dropout, for tests that need a clean cloud"}
  depth_noise: {value: 0.005, unit: m,
      why: "the ideal model's depth std at 1 m; grows with depth squared"}
  depth_dropout: {value: 0.01, unit: ratio,
      why: "the ideal model's share of cloud pixels without depth"}
  depth_max: {value: 6.0, unit: m, why: "no depth beyond this"}
  registration_shift: {value: [2, 1], unit: px, why: "cloud offset from the colour image (u, v)"}
  brightness: {value: 1.0, unit: ratio, why: "scales the colour image's value channel"}
  colour_jitter: {value: 4, unit: hsv,
      why: "paint texture amplitude: the real paint varies by a few levels pixel to pixel"}
odometry:
  scale_error: {value: 0.01, unit: ratio,
      why: "distance error; e is drawn once per run from [-scale_error, scale_error]"}
  yaw_drift: {value: 0.5, unit: deg/m,
      why: "heading error per metre driven, its sign drawn once per run"}
# Clutter (docs/world-format.md): the lab around the arena. Each kind's shape and colours;
# a colour is a name of simulator.yaml's `colours` or an HSV triple [h, s, v].
clutter:
  chair:
    colour: {value: chair_red, unit: colour, why: "the lab's red plastic seats and backs"}
    legs: {value: metal, unit: colour, why: "thin dark steel legs"}
    seat_height: {min: 0.1, max: 1.0, value: 0.45, unit: m, why: "a lab chair's seat top"}
    seat_size: {min: 0.1, max: 1.0, value: 0.42, unit: m, why: "a lab chair's seat, square"}
    back_height: {min: 0.2, max: 1.5, value: 0.85, unit: m, why: "top of the backrest"}
  table:
    colour: {value: wood_brown, unit: colour, why: "a wooden top, seen from below"}
    edge: {value: table_red, unit: colour, why: "the lab tables' red edge band"}
    legs: {value: metal, unit: colour, why: "a table's thin steel legs"}
    size: {value: [1.2, 0.6], unit: m, why: "a lab table's top, length and depth"}
    height: {min: 0.3, max: 1.5, value: 0.75, unit: m, why: "a table top's height"}
  person:
    legs: {value: denim, unit: colour, why: "blue jeans, as in the real frames"}
    colour: {value: shirt, unit: colour, why: "the body above the legs"}
    leg_height: {min: 0.3, max: 1.2, value: 0.85, unit: m, why: "from the floor to the hip"}
    leg_width: {min: 0.05, max: 0.3, value: 0.12, unit: m, why: "one leg in jeans"}
    height: {min: 1.0, max: 2.2, value: 1.75, unit: m, why: "the height of a standing adult"}
  tape:
    colour: {value: tape_yellow, unit: colour, why: "a yellow measuring tape on the floor"}
    length: {min: 0.05, max: 10.0, value: 1.5, unit: m, why: "a tape pulled out across the floor"}
    width: {min: 0.005, max: 0.2, value: 0.02, unit: m, why: "a measuring tape's blade"}
  box:
    colour: {value: cardboard, unit: colour, why: "the boxes round the lab are cardboard"}
    size: {value: [0.4, 0.3, 0.3], unit: m, why: "length, width and height; a board is a thin box"}
  robot:
    colour: {value: robot_dark, unit: colour, why: "a Kobuki base is dark grey"}
    radius: {min: 0.05, max: 0.5, value: 0.177, unit: m, why: "the radius of a Kobuki base"}
    height: {min: 0.1, max: 1.5, value: 0.45, unit: m, why: "a TurtleBot 2's stack of plates"}
# People who walk (docs/world-format.md `people:`): each walker's defaults; `path` has none.
people:
  speed: {min: 0.2, max: 1.6, value: 1.0, unit: m/s,
      why: "along the path: from a slow stroll to a hurried walk; adults walk about 1.3 m/s"}
  start: {min: 0.0, max: 3600.0, value: 0.0, unit: s,
      why: "after the start button: when the walker sets off from the path's first point"}
  repeat: {value: false, unit: bool,
      why: "false: stay at the path's end; true: walk it back and forth until the run ends"}
  legs: {value: denim, unit: colour, why: "blue jeans, as in the real frames"}
  body: {value: shirt, unit: colour, why: "the body above the legs"}
  leg_height: {min: 0.3, max: 1.2, value: 0.85, unit: m, why: "from the floor to the hip"}
  leg_width: {min: 0.05, max: 0.3, value: 0.12, unit: m, why: "one leg in jeans"}
  height: {min: 1.0, max: 2.2, value: 1.75, unit: m, why: "the height of a standing adult"}
# Light (docs/world-format.md): the room's illumination on a given day.
light:
  colour_temperature: {min: 2000.0, max: 15000.0, value: 6500.0, unit: K,
      why: "the room light's colour temperature; the camera stays balanced for
      simulator.white_balance_reference, so a lower one tints the frames yellowish, a higher one
      bluish, as the real frames vary from day to day"}
  gradient: {min: 0.0, max: 0.5, value: 0.0, unit: ratio/m,
      why: "the floor darkens by this share per metre along gradient_direction from the world's
      origin: a window on one side, lamps on the other"}
  gradient_direction: {value: 0.0, unit: deg,
      why: "the direction, world frame, the floor darkens in"}
# Fault injection (docs/world-faults.md): the defaults of each kind's settings.
faults:
  duration: {value: 2.0, unit: s,
      why: "how long a lasting fault lasts: twenty ticks, long enough to matter, short of a whole
      phase"}
  depth_holes_fraction: {value: 0.5, unit: ratio,
      why: "half the cloud missing: a sunlit patch or an IR-absorbing surface on a real D435"}
  lighting_brightness: {value: 0.6, unit: ratio,
      why: "a lamp switched off: the value channel drops by 40 %"}
  odometry_slip_factor: {value: 1.3, unit: ratio,
      why: "wheels spinning on a smooth floor report 30 % more distance than driven"}
  odometry_jump: {value: [0.05, 0.0, 3.0], unit: "m, m, deg",
      why: "a wheel-encoder glitch: the reading jumps 5 cm and 3 deg at once"}
  push: {value: [0.0, 0.04, 5.0], unit: "m, m, deg",
      why: "a person nudging the robot 4 cm sideways and 5 deg round, in the robot's frame"}
  obstacle_ahead: {value: 0.6, unit: m,
      why: "a cylinder placed this far in front of the robot's centre, inside the stopping distance
      of careless driving"}
  bumper: {value: 1, unit: index, why: "the centre bumper glitches"}
  bumper_duration: {value: 0.1, unit: s, why: "a glitch is a short press"}

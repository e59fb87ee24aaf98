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
  depth_noise: {value: 0.005, unit: m, why: "D435 depth std at 1 m; grows with depth squared"}
  depth_dropout: {value: 0.01, unit: ratio, why: "share of cloud pixels without depth"}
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

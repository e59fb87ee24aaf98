# The plugin's config section `spin` (the entry point's name), in franklin's form:
#   name: {value, unit, why} and optionally min/max.
# `franklin --config FILE` overrides it with plain values: spin: {turn_rate: 0.8}
turns: {min: 0.25, max: 5.0, value: 1.0, unit: turn,
    why: "one full turn brings everything round the robot through the camera's 55 deg view"}
turn_rate: {min: 0.1, max: 3.14159, value: 1.5, unit: rad/s,
    why: "about half the Kobuki's top turn rate: fast, and the colour frames stay sharp"}
slow_down_gain: {min: 0.5, max: 20.0, value: 3.0, unit: 1/s,
    why: "the turn rate per radian still to go near the end: the turn eases in instead of
    overshooting"}
min_turn_rate: {min: 0.05, max: 1.0, value: 0.2, unit: rad/s,
    why: "below this the Kobuki's wheels stall on the lab's floor"}
finish_tolerance: {min: 0.1, max: 10.0, value: 1.5, unit: deg,
    why: "close enough to the whole turn: the filtered yaw itself is good to about a degree"}

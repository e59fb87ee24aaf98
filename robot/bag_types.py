"""The ROS 1 message types of a mission's bag, from `rosbags` (pure Python, no ROS).

ROS Noetic's standard messages come with rosbags; the Kobuki's own (kobuki_msgs) and
tf2_msgs/TFMessage are registered here from their .msg definitions, so that any ROS tool
reads them by the same md5 sums as on the lab robot.
"""

from __future__ import annotations

import functools
import hashlib
import math

from rosbags.typesys import Stores, get_types_from_msg, get_typestore

_MESSAGES = {
    "kobuki_msgs/msg/BumperEvent": """
uint8 LEFT=0
uint8 CENTER=1
uint8 RIGHT=2
uint8 RELEASED=0
uint8 PRESSED=1
uint8 bumper
uint8 state
""",
    # Its constants Button0..2 are not upper case, which rosbags' parser refuses: the
    # fields are registered, and the full definition and its md5 go into the bag
    # (BUTTON_EVENT_DEFINITION), as genmsg computes them.
    "kobuki_msgs/msg/ButtonEvent": """
uint8 RELEASED=0
uint8 PRESSED=1
uint8 button
uint8 state
""",
    "kobuki_msgs/msg/Sound": """
uint8 ON=0
uint8 OFF=1
uint8 RECHARGE=2
uint8 BUTTON=3
uint8 ERROR=4
uint8 CLEANINGSTART=5
uint8 CLEANINGEND=6
uint8 value
""",
    "tf2_msgs/msg/TFMessage": "geometry_msgs/TransformStamped[] transforms\n",
}

BUTTON_EVENT_DEFINITION = ("uint8 Button0=0\nuint8 Button1=1\nuint8 Button2=2\n"
                           "uint8 RELEASED=0\nuint8 PRESSED=1\nuint8 button\nuint8 state")
BUTTON_EVENT_MD5 = hashlib.md5(BUTTON_EVENT_DEFINITION.encode()).hexdigest()

COMPRESSED_DEPTH_FORMAT = "16UC1; compressedDepth png"
# compressed_depth_image_transport's ConfigHeader ahead of the PNG: the format (int32,
# 1 = PNG) and two float32 depth-quantisation parameters, unused for 16UC1.
COMPRESSED_DEPTH_HEADER = bytes([1, 0, 0, 0]) + bytes(8)


@functools.cache
def typestore():
    store = get_typestore(Stores.ROS1_NOETIC)
    for name, text in _MESSAGES.items():
        store.register(get_types_from_msg(text, name))
    return store


def msg(msgtype: str, /, **fields):
    """A message of its type's name ("sensor_msgs/msg/Image")."""
    return typestore().types[msgtype](**fields)


def time_msg(t: float):
    secs = math.floor(t)
    nsec = min(round((t - secs) * 1e9), 999_999_999)
    return msg("builtin_interfaces/msg/Time", sec=int(secs), nanosec=int(nsec))


def header(t: float, seq: int, frame_id: str):
    return msg("std_msgs/msg/Header", seq=int(seq), stamp=time_msg(t), frame_id=frame_id)


def seconds(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9

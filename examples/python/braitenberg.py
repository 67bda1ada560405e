"""A Braitenberg wanderer: the crisp reactive baseline, written against Edi's Python API.

Run it on a level (it ignores the task, as a vehicle of Braitenberg's would):
    build/edi run levels/wander.json --mind python:examples/python/braitenberg.py

Each control cycle act(obs) gets the latest range of each sonar and returns
(forward m/s, turn rad/s). Obstacles on the left push the robot's turn to the right and the
other way round, and the nearer what is ahead, the slower it drives (vehicle 3b: "explorer").
"""
import math

_mounts = []        # (x, y, beam angle) of each transducer, robot frame
_max_speed = 0.6
_max_turn = 1.7
_range = 5.0
_escape = 0         # turn direction held while the way ahead stays blocked
_last = (0.0, 0.0)  # the command of the cycle before, for smoothing


def reset(info):
    """Called once per episode with what the robot knows of itself and its task."""
    global _mounts, _max_speed, _max_turn, _range, _escape, _last
    body = info["body"]
    _mounts = body["sonar_mounts"]
    _max_speed = body["max_speed_mps"]
    _max_turn = body["max_turn_rps"]
    _range = body["sonar_range_m"]
    _escape = 0
    _last = (0.0, 0.0)


def _smooth(speed, turn):
    """A first-order lag on the command: a vehicle's motors do not jump."""
    global _last
    _last = (_last[0] + 0.25 * (speed - _last[0]), _last[1] + 0.25 * (turn - _last[1]))
    return _last


def act(obs):
    global _escape
    front = _range
    push = 0.0  # > 0: more on the right, turn left
    for r, (_, _, angle) in zip(obs["sonar"], _mounts):
        a = math.atan2(math.sin(angle), math.cos(angle))
        if abs(a) < 0.6:
            front = min(front, r)
        if abs(a) < 1.7:
            # Nearer obstacles weigh more; the sign of sin(angle) says which side.
            push -= math.sin(a) * max(0.0, 1.5 - r) / 1.5
    if front < 0.5:
        # Blocked: turn on the spot, always the same way until the front clears.
        if _escape == 0:
            _escape = 1 if push >= 0 else -1
        return _smooth(0.0, _escape * 0.8 * _max_turn)
    _escape = 0
    speed = _max_speed * 0.6 * min(1.0, (front - 0.4) / 1.2)
    turn = max(-1.0, min(1.0, 1.5 * push)) * _max_turn * 0.6
    return _smooth(speed, turn)

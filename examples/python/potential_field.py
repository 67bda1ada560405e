"""A potential-field go-to: a navigation function over the prior map plus sonar repulsion.

    build/edi run levels/room5.json --mind python:examples/python/potential_field.py

reset(info) rasterizes the robot's prior map (walls, furniture, the doors it believes
open) and computes each cell's distance to the goal (a wavefront: the navigation function
of Latombe, a potential without local minima on the map). act(obs) follows its descent
from where odometry says the robot is, pushed away from the echoes the sonars see now.

It has no self-localization and no replanning: odometry drifts, so on long routes it meets
door frames, and a door found closed stops it. It is the baseline the fuzzy mind's
anchoring, localization and plans are measured against. For a fetch it drives to the
pickup, waits there until the load cell says the cup is full, then drives to the delivery.
"""
import math
from collections import deque

CELL = 0.2

_grid = None          # True where the robot's centre may not be
_dist = {}            # goal place -> wavefront distances, per cell
_info = None
_mounts = []
_goal = None


def _segment_distance(px, py, ax, ay, bx, by):
    dx, dy = bx - ax, by - ay
    L = dx * dx + dy * dy
    t = 0.0 if L == 0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / L))
    return math.hypot(px - ax - t * dx, py - ay - t * dy)


def _rasterize(info):
    w, h = info["map"]["size"]
    nx, ny = int(math.ceil(w / CELL)), int(math.ceil(h / CELL))
    grow = info["body"]["radius_m"] + 0.1
    blocked = [[False] * ny for _ in range(nx)]

    def paint(a, b, r, value):
        i0 = max(0, int((min(a[0], b[0]) - r) / CELL))
        i1 = min(nx - 1, int((max(a[0], b[0]) + r) / CELL) + 1)
        j0 = max(0, int((min(a[1], b[1]) - r) / CELL))
        j1 = min(ny - 1, int((max(a[1], b[1]) + r) / CELL) + 1)
        for i in range(i0, i1 + 1):
            for j in range(j0, j1 + 1):
                if _segment_distance((i + 0.5) * CELL, (j + 0.5) * CELL, a[0], a[1], b[0], b[1]) < r:
                    blocked[i][j] = value

    for a, b, thickness in info["map"]["walls"]:
        paint(a, b, thickness / 2 + grow, True)
    # The doors the map believes open are gaps in their walls. The robot's centre passes
    # where the opening, less the grown jambs, leaves room: along the stretch where the map
    # says the door may be, its ends brought in by the growth.
    for d in info["map"]["doors"]:
        if not d["open"]:
            continue
        (ax, ay), (bx, by) = d["stretch"]
        L = math.hypot(bx - ax, by - ay)
        ux, uy = ((bx - ax) / L, (by - ay) / L) if L > 1e-9 else (0.0, 0.0)
        inset = min(grow, d["width_m"] / 2) if L > 1e-9 else 0.0
        inset = min(inset, L / 2)
        paint((ax + ux * inset, ay + uy * inset), (bx - ux * inset, by - uy * inset), grow + 0.15, False)
    # Furniture the map knows: a circle as its centre grown by its radius, a box as its
    # sides and diagonals grown.
    for f in info["map"]["furniture"]:
        cx, cy = f["center"]
        if f["shape"] == "circle":
            paint((cx, cy), (cx, cy), f["radius_m"] + grow, True)
            continue
        hw, hh = f["size"][0] / 2, f["size"][1] / 2
        c, s = math.cos(f["angle_rad"]), math.sin(f["angle_rad"])
        corners = [(cx + c * u - s * v, cy + s * u + c * v) for u, v in ((-hw, -hh), (hw, -hh), (hw, hh), (-hw, hh))]
        for k in range(4):
            paint(corners[k], corners[(k + 1) % 4], grow, True)
        paint(corners[0], corners[2], grow, True)
        paint(corners[1], corners[3], grow, True)
    return blocked


def _wavefront(place):
    nx, ny = len(_grid), len(_grid[0])
    x0, y0, x1, y1 = _info["map"]["places"][place]["rect"]
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    dist = [[math.inf] * ny for _ in range(nx)]
    todo = deque()
    for i in range(nx):  # the goal: the free cells within 0.3 m of the place's middle
        for j in range(ny):
            if not _grid[i][j] and math.hypot((i + 0.5) * CELL - cx, (j + 0.5) * CELL - cy) < 0.3:
                dist[i][j] = 0.0
                todo.append((i, j))
    steps = [(1, 0, 1.0), (-1, 0, 1.0), (0, 1, 1.0), (0, -1, 1.0),
             (1, 1, 1.414), (1, -1, 1.414), (-1, 1, 1.414), (-1, -1, 1.414)]
    while todo:
        i, j = todo.popleft()
        for di, dj, c in steps:
            a, b = i + di, j + dj
            if 0 <= a < nx and 0 <= b < ny and not _grid[a][b] and dist[i][j] + c < dist[a][b]:
                dist[a][b] = dist[i][j] + c
                todo.append((a, b))
    return dist


def _descent(x, y, dist):
    """The direction of steepest descent of the navigation function about (x, y)."""
    nx, ny = len(dist), len(dist[0])
    i, j = int(x / CELL), int(y / CELL)
    here = dist[i][j] if 0 <= i < nx and 0 <= j < ny else math.inf
    best = None
    for di in (-2, -1, 0, 1, 2):
        for dj in (-2, -1, 0, 1, 2):
            a, b = i + di, j + dj
            if (di or dj) and 0 <= a < nx and 0 <= b < ny and dist[a][b] < here:
                here, best = dist[a][b], (di, dj)
    if best is None:
        return None
    n = math.hypot(*best)
    return best[0] / n, best[1] / n


def reset(info):
    """Called once per episode with the task, the prior map and the body."""
    global _grid, _dist, _info, _mounts, _goal
    _info = info
    _mounts = info["body"]["sonar_mounts"]
    _grid = _rasterize(info)
    _dist = {}
    task = info["task"]
    _goal = task.get("place") or task.get("pickup")


def act(obs):
    global _goal
    task = _info["task"]
    if task["kind"] == "fetch" and obs["cup"]:
        _goal = task["deliver"]
    if _goal is None:
        return 0.0, 0.0  # wander and localize are not go-tos
    x, y, heading = obs["odometry"]
    x0, y0, x1, y1 = _info["map"]["places"][_goal]["rect"]
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    if math.hypot(cx - x, cy - y) < 0.35:
        return 0.0, 0.0  # there (or, for a fetch, waiting for the coffee)
    if _goal not in _dist:
        _dist[_goal] = _wavefront(_goal)
    d = _descent(x, y, _dist[_goal])
    fx, fy = d if d else (cx - x, cy - y)
    # Repulsion from every echo within 0.6 m, turned into the map frame.
    c, s = math.cos(heading), math.sin(heading)
    front = 5.0
    for r, (mx, my, angle) in zip(obs["sonar"], _mounts):
        if abs(math.atan2(math.sin(angle), math.cos(angle))) < 0.3:
            front = min(front, r)
        if r < 0.6:
            ex, ey = mx + r * math.cos(angle), my + r * math.sin(angle)
            n = math.hypot(ex, ey)
            k = 0.25 * (0.6 - r) / 0.6
            fx -= k * (c * ex - s * ey) / n
            fy -= k * (s * ex + c * ey) / n
    want = math.atan2(fy, fx)
    err = math.atan2(math.sin(want - heading), math.cos(want - heading))
    body = _info["body"]
    clear = 0.0 if front < 0.3 else min(1.0, max(0.15, (front - 0.3) / 0.8))
    speed = body["max_speed_mps"] * 0.6 * max(0.0, math.cos(err)) * clear
    turn = max(-1.0, min(1.0, 1.8 * err)) * body["max_turn_rps"] * 0.7
    return speed, turn

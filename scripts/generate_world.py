#!/usr/bin/env python3
"""Writes a generated environment file (docs/config.md, "Environment files") for worlds the
strategies were not developed on: two families, each fully determined by its seed.

  rooms    rectangular rooms joined by doorways, some of them along corridors: a recursive
           split of the box into rooms by walls one unit thick, each wall with a doorway
  clutter  an open box with random convex obstacles, each at least a robot width and a half
           from the others and from the box's sides

Usage:
  generate_world.py FAMILY SEED [--out FILE]     one world (stdout without --out)
  generate_world.py --all DIR                    the committed set, configs/environments/generated

The parameters below were fixed from the seed worlds and the seed robot (2 x 1.5 units) before
any strategy was run in a generated world, and are never adjusted after seeing a result:

- extent: a square of side 50 to 70 units, the seed worlds' range (seed-one and seed-two 50,
  seed-three 70);
- rooms: walls 1 unit thick (as seed-two's), doorways 4 to 5 units clear (seed-two's are 4 to
  5), rooms at least 8 units a side between wall centres and split further, half the time
  when no side is over 20 and always otherwise, when a wall fits clear of the doorways of the
  walls it meets (seed-two's rooms are about 15; committed rooms have sides of 8 to 28.5), a
  doorway at least 1 unit from the wall's ends; a split of the top two levels is, with
  probability 1/2, a corridor 4 to 6 units clear with a doorway every 15 units of its walls;
- clutter: one obstacle per 100 square units (25 in a 50 x 50 box), each a convex polygon of 4
  to 8 vertices inside a circle of radius 1 to 3.5 units (seed-one's obstacles are 1 x 10 to
  10 x 10), stretched by up to 2:1 and rotated; circles at least 2.5 units apart and from the
  sides, so the robot fits through every gap;
- beacons as the seed worlds place them: a 3 x 3 square near the centre, two (4.5 units either
  side of the centre, as seed-three's) when the box is larger than 60 x 60; at least 3 units
  from every wall or obstacle;
- the start: heading 0 at the centre of the room nearest the origin (rooms), or at (5, 5), the
  seed suite's start, kept 3 units clear of obstacles (clutter).

Only the standard library; the stream is Python's Mersenne Twister seeded with "FAMILY:SEED",
and only random() is drawn from it, whose sequence Python keeps stable across versions.
"""
import argparse
import math
import os
import random
import sys

FAMILIES = ("rooms", "clutter")
#: The committed set: (family, seed), written by --all.
COMMITTED = [("rooms", 1), ("rooms", 2), ("rooms", 3), ("clutter", 1), ("clutter", 2),
             ("clutter", 3)]

SIDE = (50, 70)               # the box's side, units (inclusive range of integers)
WALL = 1.0                    # wall thickness
DOOR = (4.0, 5.0)             # doorway's clear width
DOOR_END = 1.0                # doorway to the wall's end, beyond the perpendicular wall's surface
ROOM = (8.0, 20.0)            # room side between wall centres: smallest; above the largest, split
CORRIDOR = (4.0, 6.0)         # corridor's clear width
CORRIDOR_CHANCE = 0.5         # a split of the top two levels is a corridor
CORRIDOR_DOOR_EVERY = 15.0    # a corridor wall has a doorway per this many units
OBSTACLE_AREA = 100.0         # square units of box per clutter obstacle
OBSTACLE_RADIUS = (1.0, 3.5)  # clutter obstacle's circle
OBSTACLE_VERTICES = (4, 8)
OBSTACLE_STRETCH = 2.0        # largest ratio of a clutter obstacle's axes
GAP = 2.5                     # clutter: least distance between circles, and to the sides
BEACON = 3.0                  # beacon square's side
BEACON_CLEAR = 3.0            # beacon to any wall or obstacle
TWO_BEACONS_ABOVE = 60        # a box of larger side has two beacons
BEACON_OFFSET = (4.5, 1.5)    # the two beacons' offsets from the centre (seed-three's)
START = (5.0, 5.0)            # clutter's start (the seed suite's)
START_CLEAR = 3.0             # clutter: start to any obstacle's circle


class Stream:
    """The world's random numbers: only random() of a Mersenne Twister, stable across Pythons."""

    def __init__(self, family, seed):
        self.rng = random.Random(f"{family}:{seed}")

    def uniform(self, lo, hi):
        return lo + (hi - lo) * self.rng.random()

    def integer(self, lo, hi):
        """An integer in [lo, hi], both included."""
        return min(hi, lo + int(self.rng.random() * (hi - lo + 1)))

    def chance(self, p):
        return self.rng.random() < p


def half(v):
    """v rounded to a multiple of 0.5: walls and doorways on a half-unit lattice."""
    return math.floor(v * 2.0 + 0.5) / 2.0


def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def rect_distance(p, r):
    """Distance from point p to the axis-aligned rectangle r = (x0, y0, x1, y1)."""
    dx = max(r[0] - p[0], 0.0, p[0] - r[2])
    dy = max(r[1] - p[1], 0.0, p[1] - r[3])
    return math.hypot(dx, dy)


def count(n, noun):
    """n and the noun, plural unless n is 1: 1 room, 2 rooms."""
    return f"{n} {noun}{'' if n == 1 else 's'}"


# ---------------------------------------------------------------------------------------------
# Rooms and corridors


class Rooms:
    def __init__(self, stream, side):
        self.s = stream
        self.side = side
        self.walls = []     # (x0, y0, x1, y1) wall rectangles, the doorways cut out
        self.doors = []     # (axis, line, a, b): a doorway in a wall along `axis` at `line`
        self.rooms = []     # leaf rectangles (x0, y0, x1, y1) between wall centres
        self.corridors = []

    def blocked(self, axis, s, lo, hi):
        """Whether a wall across `axis` at s, from lo to hi on the other axis, would end in a
        doorway of the walls it meets (axis 'x': a vertical wall at x = s)."""
        other = "y" if axis == "x" else "x"
        for (a, line, d0, d1) in self.doors:
            if a == other and (abs(line - lo) < 1e-9 or abs(line - hi) < 1e-9):
                if d0 - WALL / 2 - DOOR_END <= s <= d1 + WALL / 2 + DOOR_END:
                    return True
        return False

    def wall(self, axis, s, lo, hi, doors):
        """A wall across `axis` at s from lo to hi, with `doors` doorways, one per equal part."""
        cuts = []
        part = (hi - lo) / doors
        for k in range(doors):
            width = half(self.s.uniform(*DOOR))
            a0 = lo + k * part + WALL / 2 + DOOR_END
            a1 = lo + (k + 1) * part - WALL / 2 - DOOR_END - width
            a = half(self.s.uniform(a0, max(a0, a1)))
            cuts.append((a, a + width))
            self.doors.append((axis, s, a, a + width))
        # The wall's pieces between the doorways, from lo - half a wall to hi + half a wall
        # (into the walls it meets; clipped to the box).
        edges = [max(0.0, lo - WALL / 2)]
        for a, b in cuts:
            edges += [a, b]
        edges.append(min(float(self.side), hi + WALL / 2))
        for k in range(0, len(edges), 2):
            p0, p1 = edges[k], edges[k + 1]
            if p1 - p0 <= 1e-9:
                continue
            if axis == "x":
                self.walls.append((s - WALL / 2, p0, s + WALL / 2, p1))
            else:
                self.walls.append((p0, s - WALL / 2, p1, s + WALL / 2))

    def position(self, axis, lo, hi, span_lo, span_hi, room):
        """A split position in [lo + room, hi - room] on the half-unit lattice whose wall does
        not end in a doorway, or None after 20 draws."""
        for _ in range(20):
            if hi - lo < 2 * room:
                return None
            s = half(self.s.uniform(lo + room, hi - room))
            if lo + room - 1e-9 <= s <= hi - room + 1e-9 and \
                    not self.blocked(axis, s, span_lo, span_hi):
                return s
        return None

    def split(self, r, depth):
        x0, y0, x1, y1 = r
        w, h = x1 - x0, y1 - y0
        if max(w, h) <= ROOM[1] and self.s.chance(0.5):
            self.rooms.append(r)
            return
        # The longer side is cut (a vertical wall when the box is wider than high), then the
        # other if the longer cannot be.
        for axis in (("x", "y") if w >= h else ("y", "x")):
            lo, hi, span_lo, span_hi = (x0, x1, y0, y1) if axis == "x" else (y0, y1, x0, x1)
            if depth <= 1 and self.s.chance(CORRIDOR_CHANCE):
                width = half(self.s.uniform(*CORRIDOR)) + WALL  # between the walls' centres
                s = self.position(axis, lo, hi - width, span_lo, span_hi, ROOM[0])
                if s is not None and not self.blocked(axis, s + width, span_lo, span_hi):
                    doors = max(1, int((span_hi - span_lo) // CORRIDOR_DOOR_EVERY))
                    self.wall(axis, s, span_lo, span_hi, doors)
                    self.wall(axis, s + width, span_lo, span_hi, doors)
                    if axis == "x":
                        self.corridors.append((s, y0, s + width, y1))
                        self.split((x0, y0, s, y1), depth + 1)
                        self.split((s + width, y0, x1, y1), depth + 1)
                    else:
                        self.corridors.append((x0, s, x1, s + width))
                        self.split((x0, y0, x1, s), depth + 1)
                        self.split((x0, s + width, x1, y1), depth + 1)
                    return
            s = self.position(axis, lo, hi, span_lo, span_hi, ROOM[0])
            if s is None:
                continue
            self.wall(axis, s, span_lo, span_hi, 1)
            if axis == "x":
                self.split((x0, y0, s, y1), depth + 1)
                self.split((s, y0, x1, y1), depth + 1)
            else:
                self.split((x0, y0, x1, s), depth + 1)
                self.split((x0, s, x1, y1), depth + 1)
            return
        self.rooms.append(r)


def rooms_world(stream):
    side = stream.integer(*SIDE)
    world = Rooms(stream, side)
    world.split((0.0, 0.0, float(side), float(side)), 0)
    first = min(world.rooms, key=lambda r: (r[0] + r[1], r[1], r[0]))
    start = ((first[0] + first[2]) / 2, (first[1] + first[3]) / 2)
    walls = list(world.walls)
    clear = lambda p: min((rect_distance(p, w) for w in walls), default=math.inf)
    beacons = place_beacons(side, clear, start)
    polygons = [(False, rect(*w)) for w in walls]
    notes = [f"{count(len(world.rooms), 'room')}, {count(len(world.corridors), 'corridor')}, "
             f"{count(len(world.doors), 'doorway')}"]
    return side, start, beacons, polygons, notes


# ---------------------------------------------------------------------------------------------
# Clutter


def convex(stream, centre, radius):
    """A convex polygon inside the circle: vertices on the circle at sorted random angles,
    squeezed along one axis by up to OBSTACLE_STRETCH and rotated (an affine image of a convex
    polygon is convex)."""
    k = stream.integer(*OBSTACLE_VERTICES)
    angles = sorted(stream.uniform(0.0, 2 * math.pi) for _ in range(k))
    squeeze = stream.uniform(1.0 / OBSTACLE_STRETCH, 1.0)
    turn = stream.uniform(0.0, math.pi)
    c, s = math.cos(turn), math.sin(turn)
    points = []
    for a in angles:
        x, y = radius * math.cos(a), radius * squeeze * math.sin(a)
        points.append((centre[0] + c * x - s * y, centre[1] + s * x + c * y))
    return points


def clutter_world(stream):
    side = stream.integer(*SIDE)
    start = START
    circles = []  # (centre, radius) of the obstacles
    # The beacons first (they stand near the centre in every seed world), in an empty box.
    box = lambda p: min(p[0], p[1], side - p[0], side - p[1])
    beacons = place_beacons(side, box, start)
    # Circles to keep obstacles off, the radius less GAP (which the test below adds to every
    # pair): the beacons' squares by BEACON_CLEAR, the start by START_CLEAR.
    keep = [((b[0], b[1]), BEACON / math.sqrt(2) + BEACON_CLEAR - GAP) for b in beacons]
    keep.append((start, START_CLEAR - GAP))
    wanted = round(side * side / OBSTACLE_AREA)
    polygons = []
    for _ in range(200 * wanted):
        if len(circles) == wanted:
            break
        r = stream.uniform(*OBSTACLE_RADIUS)
        lo, hi = r + GAP, side - r - GAP
        c = (stream.uniform(lo, hi), stream.uniform(lo, hi))
        if any(math.dist(c, o) < r + ro + GAP for o, ro in circles + keep):
            continue
        circles.append((c, r))
        polygons.append((False, convex(stream, c, r)))
    notes = [f"{len(circles)} obstacles of {wanted} wanted"]
    return side, start, beacons, polygons, notes


# ---------------------------------------------------------------------------------------------
# Beacons, and the file


def place_beacons(side, clearance, start):
    """Beacon squares' centres: the centre of the box (or the two points BEACON_OFFSET either
    side of it), each moved to the nearest point of a half-unit spiral around it whose square
    is BEACON_CLEAR from every obstacle (`clearance` of a point: distance to the nearest) and
    from the box's sides, and at least 6 units from the start."""
    c = side / 2
    if side > TWO_BEACONS_ABOVE:
        targets = [(c - BEACON_OFFSET[0], c - BEACON_OFFSET[1]),
                   (c + BEACON_OFFSET[0], c + BEACON_OFFSET[1])]
    else:
        targets = [(c, c)]
    h = BEACON / 2
    placed = []
    for t in targets:
        candidates = sorted(((i * 0.5, j * 0.5) for i in range(-40, 41) for j in range(-40, 41)),
                            key=lambda d: (d[0] * d[0] + d[1] * d[1], d[1], d[0]))
        for dx, dy in candidates:
            p = (t[0] + dx, t[1] + dy)
            square = (p[0] - h, p[1] - h, p[0] + h, p[1] + h)
            if min(p[0], p[1], side - p[0], side - p[1]) < h + BEACON_CLEAR:
                continue
            if math.dist(p, start) < 6.0:
                continue
            if any(rect_distance(q, square) < BEACON + BEACON_CLEAR for q in placed):
                continue
            # Its square is at least BEACON_CLEAR from every obstacle when its centre is the
            # half-diagonal further (sufficient, a little cautious along a wall).
            if clearance(p) < h * math.sqrt(2) + BEACON_CLEAR:
                continue
            placed.append(p)
            break
        else:
            raise RuntimeError(f"no place for a beacon near {t}")
    return placed


def number(v):
    text = f"{v:.2f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def write(family, seed, out):
    stream = Stream(family, seed)
    side, start, beacons, polygons, notes = (rooms_world if family == "rooms" else
                                             clutter_world)(stream)
    h = BEACON / 2
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- Generated: scripts/generate_world.py {family} {seed} (the parameters are in",
             "     the script's header, fixed before any strategy was run here; never edit this",
             f"     file by hand). {side} x {side}, {notes[0]}, "
             f"{count(len(beacons), 'beacon')}. -->",
             f'<environment width="{side}" height="{side}" '
             f'start="{number(start[0])} {number(start[1])} 0">']
    for b in beacons:
        lines.append('  <polygon beacon="true">')
        lines.append("    " + vertices(rect(b[0] - h, b[1] - h, b[0] + h, b[1] + h)))
        lines.append("  </polygon>")
    for _, points in polygons:
        lines.append("  <polygon>" + vertices(points) + "</polygon>")
    lines.append("</environment>")
    out.write("\n".join(lines) + "\n")


def vertices(points):
    return "".join(f'<vertex x="{number(x)}" y="{number(y)}"/>' for x, y in points)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("family", nargs="?", choices=FAMILIES)
    parser.add_argument("seed", nargs="?", type=int)
    parser.add_argument("--out", help="write here instead of stdout")
    parser.add_argument("--all", metavar="DIR", help="write the committed set into DIR")
    args = parser.parse_args(argv)
    if args.all:
        os.makedirs(args.all, exist_ok=True)
        for family, seed in COMMITTED:
            with open(os.path.join(args.all, f"{family}-{seed}.xml"), "w") as f:
                write(family, seed, f)
        return 0
    if args.family is None or args.seed is None:
        parser.error("give FAMILY and SEED, or --all DIR")
    if args.out:
        with open(args.out, "w") as f:
            write(args.family, args.seed, f)
    else:
        write(args.family, args.seed, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

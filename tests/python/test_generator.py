"""scripts/generate_world.py: deterministic for a seed, the committed worlds are what it writes,
its worlds load, the start is free and the free space is one piece (a flood fill on a raster of
the world written here, from the XML alone)."""

import math
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import CONFIGS, SOURCE, cli

SCRIPT = SOURCE / "scripts" / "generate_world.py"
GENERATED = CONFIGS / "environments" / "generated"
COMMITTED = [("rooms", 1), ("rooms", 2), ("rooms", 3), ("clutter", 1), ("clutter", 2),
             ("clutter", 3)]
#: More seeds than the committed ones, for the properties.
SEEDS = COMMITTED + [(f, s) for f in ("rooms", "clutter") for s in (4, 5, 17)]
ROBOT = (2.0, 1.5)  # the seed robot (configs/example.xml): width along the heading, height
CELL = 0.25         # the raster's cell side, units


def generate(family, seed):
    done = subprocess.run([sys.executable, str(SCRIPT), family, str(seed)], capture_output=True,
                          text=True, timeout=120, check=True)
    return done.stdout


def parse(text):
    """(width, height, start (x, y, heading), polygons [(beacon, [(x, y), ...])])."""
    root = ET.fromstring(text)
    start = tuple(float(v) for v in root.get("start").split())
    polygons = []
    for p in root.findall("polygon"):
        points = [(float(v.get("x")), float(v.get("y"))) for v in p.findall("vertex")]
        polygons.append((p.get("beacon") == "true", points))
    return float(root.get("width")), float(root.get("height")), start, polygons


def segment_distance(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    px, py = p[0] - a[0], p[1] - a[1]
    t = 0.0 if ax == ay == 0 else max(0.0, min(1.0, (px * ax + py * ay) / (ax * ax + ay * ay)))
    return math.hypot(px - t * ax, py - t * ay)


def inside(p, points):
    """Even-odd rule."""
    c = False
    for k in range(len(points)):
        (x0, y0), (x1, y1) = points[k - 1], points[k]
        if (y0 > p[1]) != (y1 > p[1]) and p[0] < x0 + (p[1] - y0) * (x1 - x0) / (y1 - y0):
            c = not c
    return c


def polygon_distance(p, points):
    """0 inside, else the distance to the nearest edge."""
    if inside(p, points):
        return 0.0
    return min(segment_distance(p, points[k - 1], points[k]) for k in range(len(points)))


def raster(width, height, polygons, clear):
    """Cells whose centre is more than `clear` from every polygon and from the box's sides."""
    nx, ny = int(width / CELL), int(height / CELL)
    free = [[True] * nx for _ in range(ny)]
    for j in range(ny):
        for i in range(nx):
            x, y = (i + 0.5) * CELL, (j + 0.5) * CELL
            if min(x, y, width - x, height - y) <= clear:
                free[j][i] = False
    for _, points in polygons:
        x0 = min(p[0] for p in points) - clear
        x1 = max(p[0] for p in points) + clear
        y0 = min(p[1] for p in points) - clear
        y1 = max(p[1] for p in points) + clear
        for j in range(max(0, int(y0 / CELL)), min(ny, int(y1 / CELL) + 1)):
            for i in range(max(0, int(x0 / CELL)), min(nx, int(x1 / CELL) + 1)):
                if free[j][i] and polygon_distance(((i + 0.5) * CELL, (j + 0.5) * CELL),
                                                   points) <= clear:
                    free[j][i] = False
    return free


def components(free):
    """4-connected labels of the free cells: (label grid, number of components)."""
    ny, nx = len(free), len(free[0])
    label = [[-1] * nx for _ in range(ny)]
    count = 0
    for j0 in range(ny):
        for i0 in range(nx):
            if not free[j0][i0] or label[j0][i0] >= 0:
                continue
            label[j0][i0] = count
            stack = [(i0, j0)]
            while stack:
                i, j = stack.pop()
                for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                    a, b = i + di, j + dj
                    if 0 <= a < nx and 0 <= b < ny and free[b][a] and label[b][a] < 0:
                        label[b][a] = count
                        stack.append((a, b))
            count += 1
    return label, count


@pytest.mark.parametrize("family,seed", COMMITTED)
def test_committed_worlds_are_what_the_generator_writes(family, seed):
    assert (GENERATED / f"{family}-{seed}.xml").read_text() == generate(family, seed)


def test_deterministic_for_a_seed_and_different_across_seeds():
    for family in ("rooms", "clutter"):
        assert generate(family, 9) == generate(family, 9)
        assert generate(family, 9) != generate(family, 10)
    assert generate("rooms", 9) != generate("clutter", 9)


@pytest.mark.parametrize("family,seed", SEEDS)
def test_start_is_free_and_the_free_space_is_one_piece(family, seed):
    width, height, start, polygons = parse(generate(family, seed))
    assert 50 <= width == height <= 70
    beacons = [p for b, p in polygons if b]
    assert len(beacons) == (2 if width > 60 else 1)
    for points in beacons:  # near the centre, as the seed worlds have them
        cx = sum(p[0] for p in points) / len(points)
        cy = sum(p[1] for p in points) / len(points)
        assert math.hypot(cx - width / 2, cy - height / 2) < 12.0
    # The start: the robot could turn on the spot there (its half-diagonal clear of everything).
    assert start[2] == 0.0
    half_diagonal = 0.5 * math.hypot(*ROBOT)
    x, y = start[0], start[1]
    assert min(x, y, width - x, height - y) > half_diagonal
    assert min(polygon_distance((x, y), p) for _, p in polygons) > half_diagonal
    # Every place the robot's centre can be with half its width clear of everything (so it can
    # pass there sideways) is one 4-connected piece with the start in it: no room is closed off.
    free = raster(width, height, polygons, 0.5 * ROBOT[0])
    label, count = components(free)
    assert count == 1, f"{count} separate pieces of free space"
    assert label[int(y / CELL)][int(x / CELL)] == 0
    # And it is most of the world (a wall, or a failed placement, filling the box would not do).
    cells = sum(row.count(True) for row in free)
    assert cells * CELL * CELL > 0.5 * width * height


@pytest.mark.parametrize("family,seed", COMMITTED)
def test_the_committed_worlds_load_with_the_seed_robot(tmp_path, family, seed):
    base = (CONFIGS / "example.xml").read_text()
    head, rest = base.split("<environment width=\"50\" height=\"50\">", 1)
    rest = rest.split("</environment>", 1)[1]
    rest = rest.replace('<start><vertex x="5" y="5" angle="0"/></start>', "")
    config = tmp_path / "config.xml"
    config.write_text(head + f'<environment file="{GENERATED / f"{family}-{seed}.xml"}"/>' + rest)
    code, out, err = cli("validate", config)
    assert code == 0, err
    assert f'environment "{family}-{seed}"' in out
    code, out, err = cli("run", config, "--runtime", "2", "--json")
    assert code == 0, err

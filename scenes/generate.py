#!/usr/bin/env python3
"""Writes parallax9's bundled scenes: the Hammer maps (scenes/*.vmf) and their game directory
(scenes/game/: materials, PNG textures, OBJ models). Python 3 standard library only; the output
is deterministic, and is committed with this script (CI does not run it).

    python3 scenes/generate.py            # rewrite everything
    python3 scenes/generate.py --maps     # only the .vmf files
    python3 scenes/generate.py --counts   # print what each map should compile to

Conventions (scenes/README.md): Source units, Z up; floor at z = 0; rooms are sealed by walls
that are prisms outward of each floor-plan edge (16 units thick, mitred at the corners so they
meet without gaps or overlaps), a floor slab below z = 0 and a ceiling slab above the room.
Angles are Source's "pitch yaw roll" in degrees, positive pitch looking down.
"""

import math
import os
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
GAME = os.path.join(HERE, "game")
GENERATOR = "scenes/generate.py"

WALL = 16  # wall, floor and ceiling thickness

# --------------------------------------------------------------------------------------------
# Small vector helpers (2D floor plans, 3D points)


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def mul(a, s):
    return tuple(x * s for x in a)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    length = math.sqrt(dot(a, a))
    return tuple(x / length for x in a)


def rot2(p, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return (p[0] * c - p[1] * s, p[0] * s + p[1] * c)


def direction(degrees):
    return rot2((1.0, 0.0), degrees)


def signed_area(poly):
    return 0.5 * sum(poly[i][0] * poly[(i + 1) % len(poly)][1] - poly[(i + 1) % len(poly)][0] * poly[i][1] for i in range(len(poly)))


def edge_normal(a, b):
    """Outward normal of edge a->b of a counter-clockwise polygon (seen from above)."""
    d = norm(sub(b, a))
    return (d[1], -d[0])


def num(v):
    """A coordinate as Hammer writes it: integers plain, others with up to 6 decimals."""
    r = round(v, 6)
    if abs(r) < 5e-7:
        return "0"
    if r == int(r):
        return str(int(r))
    return ("%.6f" % r).rstrip("0").rstrip(".")


def vec(v):
    return " ".join(num(x) for x in v)


# --------------------------------------------------------------------------------------------
# VMF writing


class Ids:
    """One counter for every entity, solid and side id: all ids in a map are unique."""

    def __init__(self):
        self.next = 1

    def __call__(self):
        value = self.next
        self.next += 1
        return value


def default_axes(normal):
    """Hammer's world-aligned texture axes for a face (tool faces, hidden faces)."""
    a = [abs(x) for x in normal]
    if a[2] >= a[0] and a[2] >= a[1]:
        return ((1, 0, 0), 0, 0.25), ((0, -1, 0), 0, 0.25)
    if a[0] >= a[1]:
        return ((0, 1, 0), 0, 0.25), ((0, 0, -1), 0, 0.25)
    return ((1, 0, 0), 0, 0.25), ((0, 0, -1), 0, 0.25)


def axis_text(axis):
    (x, y, z), shift, scale = axis
    return "[%s %s %s %s] %s" % (num(x), num(y), num(z), num(shift), num(scale))


class Face:
    """A side to write: its material and texture axes (None = Hammer's default axes)."""

    def __init__(self, material, uaxis=None, vaxis=None, dispinfo=None):
        self.material = material
        self.uaxis = uaxis
        self.vaxis = vaxis
        self.dispinfo = dispinfo  # a Displacement: the side becomes a displacement surface


class Displacement:
    """A side's dispinfo: power, start position (the corner the grid starts at), and per-vertex
    distances along +z and alphas (0..255) as functions of (row, column), as Hammer writes them."""

    def __init__(self, power, start, distance, alpha):
        self.power, self.start, self.distance, self.alpha = power, start, distance, alpha

    def lines(self, t):
        n = (1 << self.power) + 1

        def rows(name, value):
            u = t + "\t"
            out = [u + name, u + "{"]
            out += [u + "\t\"row%d\" \"%s\"" % (r, " ".join(value(r, c) for c in range(n))) for r in range(n)]
            return out + [u + "}"]

        out = [t + "dispinfo", t + "{", t + "\t\"power\" \"%d\"" % self.power,
               t + "\t\"startposition\" \"[%s]\"" % vec(self.start), t + "\t\"flags\" \"0\"",
               t + "\t\"elevation\" \"0\"", t + "\t\"subdiv\" \"0\""]
        out += rows("normals", lambda r, c: "0 0 1")
        out += rows("distances", lambda r, c: num(self.distance(r, c)))
        out += rows("alphas", lambda r, c: num(self.alpha(r, c)))
        return out + [t + "}"]


def plane_points(polygon, outward):
    """Three points of a face, ordered so that cross(p0 - p1, p2 - p1) points along `outward`
    (clockwise seen from outside, as Hammer writes them)."""
    best = None
    n = len(polygon)
    for i in range(1, n - 1):
        for j in range(i + 1, n):
            area = math.sqrt(dot(*(2 * [cross(sub(polygon[i], polygon[0]), sub(polygon[j], polygon[0]))])))
            if best is None or area > best[0] + 1e-9:
                best = (area, i, j)
    p0, p1, p2 = polygon[best[1]], polygon[0], polygon[best[2]]
    if dot(cross(sub(p0, p1), sub(p2, p1)), outward) < 0:
        p0, p2 = p2, p0
    assert dot(cross(sub(p0, p1), sub(p2, p1)), outward) > 0
    return p0, p1, p2


class Solid:
    def __init__(self):
        self.sides = []  # (points, outward normal, Face)


def prism(footprint, z0, z1, faces):
    """A vertical prism over a convex counter-clockwise footprint. `faces` maps "top", "bottom"
    and edge indices i (edge footprint[i] -> footprint[i+1]) to a Face; missing keys use
    faces["default"]."""
    assert signed_area(footprint) > 0, "footprint must be counter-clockwise"
    n = len(footprint)
    for i in range(n):  # convex
        a, b, c = footprint[i], footprint[(i + 1) % n], footprint[(i + 2) % n]
        assert (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) > -1e-9, "footprint must be convex"
    solid = Solid()
    top = [(p[0], p[1], z1) for p in footprint]
    bottom = [(p[0], p[1], z0) for p in footprint]
    solid.sides.append((plane_points(top, (0, 0, 1)), (0, 0, 1), faces.get("top", faces["default"])))
    solid.sides.append((plane_points(bottom, (0, 0, -1)), (0, 0, -1), faces.get("bottom", faces["default"])))
    for i in range(n):
        a, b = footprint[i], footprint[(i + 1) % n]
        quad = [(a[0], a[1], z0), (b[0], b[1], z0), (b[0], b[1], z1), (a[0], a[1], z1)]
        nx, ny = edge_normal(a, b)
        solid.sides.append((plane_points(quad, (nx, ny, 0)), (nx, ny, 0), faces.get(i, faces["default"])))
    return solid


class Entity:
    def __init__(self, classname, keys=(), solids=()):
        self.classname = classname
        self.keys = list(keys)
        self.solids = list(solids)


class Map:
    def __init__(self, name, description):
        self.name = name
        self.description = description
        self.world_solids = []
        self.entities = []

    def write(self, path):
        ids = Ids()
        out = []
        w = out.append
        w("// %s.vmf: %s" % (self.name, self.description))
        w("// Generated by %s (python3 %s); edit the generator, not this file." % (GENERATOR, GENERATOR))
        w("versioninfo\n{\n\t\"editorversion\" \"400\"\n\t\"editorbuild\" \"8864\"\n\t\"mapversion\" \"1\"\n"
          "\t\"formatversion\" \"100\"\n\t\"prefab\" \"0\"\n}")
        w("visgroups\n{\n}")
        w("viewsettings\n{\n\t\"bSnapToGrid\" \"1\"\n\t\"bShowGrid\" \"1\"\n\t\"bShowLogicalGrid\" \"0\"\n"
          "\t\"nGridSpacing\" \"16\"\n\t\"bShow3DGrid\" \"0\"\n}")

        def solid_text(solid, indent):
            t = "\t" * indent
            lines = [t + "solid", t + "{", t + "\t\"id\" \"%d\"" % ids()]
            for points, normal, face in solid.sides:
                uaxis, vaxis = (face.uaxis, face.vaxis) if face.uaxis else default_axes(normal)
                lines += [t + "\tside", t + "\t{",
                          t + "\t\t\"id\" \"%d\"" % ids(),
                          t + "\t\t\"plane\" \"%s\"" % " ".join("(%s)" % vec(p) for p in points),
                          t + "\t\t\"material\" \"%s\"" % face.material,
                          t + "\t\t\"uaxis\" \"%s\"" % axis_text(uaxis),
                          t + "\t\t\"vaxis\" \"%s\"" % axis_text(vaxis),
                          t + "\t\t\"rotation\" \"0\"",
                          t + "\t\t\"lightmapscale\" \"16\"",
                          t + "\t\t\"smoothing_groups\" \"0\""]
                if face.dispinfo:
                    lines += face.dispinfo.lines(t + "\t\t")
                lines += [t + "\t}"]
            lines += [t + "\teditor", t + "\t{", t + "\t\t\"color\" \"0 180 205\"", t + "\t\t\"visgroupshown\" \"1\"",
                      t + "\t\t\"visgroupautoshown\" \"1\"", t + "\t}", t + "}"]
            return "\n".join(lines)

        world = ["world", "{", "\t\"id\" \"%d\"" % ids(), "\t\"mapversion\" \"1\"", "\t\"classname\" \"worldspawn\"",
                 "\t\"skyname\" \"sky_day01_01\"", "\t\"maxpropscreenwidth\" \"-1\"", "\t\"detailvbsp\" \"detail.vbsp\"",
                 "\t\"detailmaterial\" \"detail/detailsprites\""]
        for solid in self.world_solids:
            world.append(solid_text(solid, 1))
        world.append("}")
        w("\n".join(world))
        for e in self.entities:
            lines = ["entity", "{", "\t\"id\" \"%d\"" % ids(), "\t\"classname\" \"%s\"" % e.classname]
            for k, v in e.keys:
                lines.append("\t\"%s\" \"%s\"" % (k, v))
            for solid in e.solids:
                lines.append(solid_text(solid, 1))
            lines += ["\teditor", "\t{", "\t\t\"color\" \"220 30 220\"", "\t\t\"visgroupshown\" \"1\"",
                      "\t\t\"visgroupautoshown\" \"1\"", "\t\t\"logicalpos\" \"[0 0]\"", "\t}", "}"]
            w("\n".join(lines))
        w("cameras\n{\n\t\"activecamera\" \"-1\"\n}")
        w("cordons\n{\n\t\"active\" \"0\"\n}")
        text = "\n".join(out) + "\n"
        with open(path, "w", newline="\n") as f:
            f.write(text)

    def counts(self):
        solids = len(self.world_solids) + sum(len(e.solids) for e in self.entities)
        sides = sum(len(s.sides) for s in self.world_solids) + sum(len(s.sides) for e in self.entities for s in e.solids)
        return len(self.entities), solids, sides


# --------------------------------------------------------------------------------------------
# Room building blocks

NODRAW = "TOOLS/TOOLSNODRAW"
TRIGGER = "TOOLS/TOOLSTRIGGER"
SKIP = "TOOLS/TOOLSSKIP"
FLOOR = "PARALLAX9/FLOOR_MIRROR"
CEILING = "Parallax9/Ceiling"
FLOOR_TILES = "PARALLAX9/FLOOR_TILES"
FLOOR_PAINTED = "PARALLAX9/FLOOR_PAINTED"
FLOOR_FRESNEL = "PARALLAX9/FLOOR_FRESNEL"
FLOOR_GREY = "PARALLAX9/FLOOR_GREY"
BLEND_PATCH = "PARALLAX9/BLEND_PATCH"


def wall_material(label):
    return "PARALLAX9/WALL_%s" % label.upper()


def wall_axes(a, b, height, shift_origin=None):
    """Texture axes for the inner face of the wall on edge a->b (counter-clockwise floor plan):
    u runs to the right of a viewer inside the room facing the wall, v down; the wall's height
    is one 256-texel tile and its length a whole number of tiles (so a letter is never cut)."""
    n = edge_normal(a, b)
    right = (n[1], -n[0], 0)  # facing the wall (looking along n), right = n x Z
    length = math.dist(a, b)
    tiles = max(1, round(length / height))
    su, sv = length / (256.0 * tiles), height / 256.0
    start = min(dot(right[:2], a), dot(right[:2], b))
    ushift = (-start / su) % 256
    vshift = (height / sv) % 256  # v = 0 (image top) at z = height
    return (right, ushift, su), ((0, 0, -1), vshift, sv)


def floor_axes(yaw=0.0, scale=1.0, origin=(0.0, 0.0)):
    """Floor and ceiling axes: u along the room's +x, v along its -y (Hammer's top view), one
    256-texel tile per 256 units; a grid line passes through `origin`."""
    u = direction(yaw)
    v = rot2((0.0, -1.0), yaw)
    ushift = (-dot(u, origin) / scale) % 256
    vshift = (-dot(v, origin) / scale) % 256
    return ((u[0], u[1], 0), ushift, scale), ((v[0], v[1], 0), vshift, scale)


def mitre(n1, n2, distance):
    """Offset of a corner whose edges have outward normals n1, n2 so that both offset edges meet."""
    s = add(n1, n2)
    return mul(s, distance / (1.0 + dot(n1, n2)))


def walls(plan, height, labels, z0=-WALL, thickness=WALL):
    """One convex wall brush outward of each edge of a counter-clockwise floor plan; neighbouring
    walls share their mitred end faces exactly, so the ring has no gaps."""
    n = len(plan)
    assert signed_area(plan) > 0
    normals = [edge_normal(plan[i], plan[(i + 1) % n]) for i in range(n)]
    corners = [mitre(normals[i - 1], normals[i], thickness) for i in range(n)]
    out = []
    for i in range(n):
        a, b = plan[i], plan[(i + 1) % n]
        footprint = [b, a, add(a, corners[i]), add(b, corners[(i + 1) % n])]
        ua, va = wall_axes(a, b, height)
        out.append(prism(footprint, z0, height + thickness, {"default": Face(NODRAW), 0: Face(wall_material(labels[i]), ua, va)}))
    return out


def floor_slab(footprint, texture_axes):
    return prism(footprint, -WALL, 0, {"default": Face(NODRAW), "top": Face(FLOOR, *texture_axes)})


def ceiling_slab(footprint, height, texture_axes):
    return prism(footprint, height, height + WALL, {"default": Face(NODRAW), "bottom": Face(CEILING, *texture_axes)})


def volume_solid(footprint, height, skip_edges=()):
    faces = {"default": Face(TRIGGER)}
    for i in skip_edges:
        faces[i] = Face(SKIP)
    return prism(footprint, 0, height, faces)


def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def angles_towards(eye, target):
    d = sub(target, eye)
    yaw = math.degrees(math.atan2(d[1], d[0])) % 360
    pitch = -math.degrees(math.atan2(d[2], math.hypot(d[0], d[1])))
    return "%s %s 0" % (num(round(pitch)), num(round(yaw) % 360))


def camera(classname, name, eye, target, fov=90):
    eye = tuple(round(c) for c in eye)
    keys = [("targetname", name), ("angles", angles_towards(eye, target)), ("origin", vec(eye))]
    if classname.lower() == "point_camera":
        keys += [("FOV", str(fov)), ("UseScreenAspectRatio", "0"), ("fogEnable", "0"), ("fogColor", "0 0 0"),
                 ("fogStart", "2048"), ("fogEnd", "4096"), ("fogMaxDensity", "1"), ("spawnflags", "0")]
    else:
        keys += [("spawnflags", "0")]
    return Entity(classname, keys)


def player_start(eye, target):
    eye = tuple(round(c) for c in eye)
    feet = (eye[0], eye[1], eye[2] - 64)
    ang = angles_towards(eye, target).split()
    return Entity("info_player_start", [("angles", "0 %s 0" % ang[1]), ("spawnflags", "0"), ("origin", vec(feet))])


def light(origin, rgb_brightness="255 244 224 250"):
    return Entity("light", [("_light", rgb_brightness), ("_lightHDR", "-1 -1 -1 1"), ("_lightscaleHDR", "1"),
                            ("_quadratic_attn", "1"), ("_linear_attn", "0"), ("_constant_attn", "0"),
                            ("_fifty_percent_distance", "0"), ("_zero_percent_distance", "0"), ("style", "0"),
                            ("origin", vec(tuple(round(c) for c in origin)))])


def even_light(origin, rgb_brightness="255 244 224 250"):
    """A light whose falloff is constant (_constant_attn 1, _quadratic_attn 0): lit by the angle alone."""
    e = light(origin, rgb_brightness)
    e.keys = [(k, {"_quadratic_attn": "0", "_constant_attn": "1"}.get(k, v)) for k, v in e.keys]
    return e


def light_spot(origin, pitch=-90, yaw=0, inner=25, outer=40, exponent=2, rgb_brightness="255 230 200 400"):
    # Hammer writes a spot's pitch both in "angles" and as "pitch" (negative looks down, as VRAD reads it).
    return Entity("light_spot", [("_light", rgb_brightness), ("_lightHDR", "-1 -1 -1 1"), ("_lightscaleHDR", "1"),
                                 ("_inner_cone", str(inner)), ("_cone", str(outer)), ("_exponent", str(exponent)),
                                 ("_quadratic_attn", "1"), ("_linear_attn", "0"), ("_constant_attn", "0"),
                                 ("_fifty_percent_distance", "0"), ("_zero_percent_distance", "0"), ("style", "0"),
                                 ("pitch", str(pitch)), ("angles", "%d %d 0" % (pitch, yaw)),
                                 ("origin", vec(tuple(round(c) for c in origin)))])


def light_environment(origin, pitch=-60, yaw=30):
    return Entity("light_environment", [("pitch", str(pitch)), ("angles", "0 %d 0" % yaw), ("_light", "255 250 235 120"),
                                        ("_lightHDR", "-1 -1 -1 1"), ("_lightscaleHDR", "1"), ("_ambient", "150 160 180 40"),
                                        ("_ambientHDR", "-1 -1 -1 1"), ("_AmbientScaleHDR", "1"), ("SunSpreadAngle", "0"),
                                        ("origin", vec(origin))])


def cubemap(origin, volume, size=7, extra=()):
    return Entity("env_cubemap", [("cubemapsize", str(size)), ("sides", ""), ("parallaxobb", volume)] + list(extra) +
                  [("origin", vec(origin))])


def volume_entity(name, solids, classname="parallax_obb"):
    return Entity(classname, [("targetname", name)], solids)


def transform_plan(plan, yaw, offset=(0.0, 0.0)):
    return [add(rot2(p, yaw), offset) for p in plan]


def box_room_common(m, plan, height, yaw, labels, volume_name, volume_class):
    """Walls, floor, ceiling and volume of a (possibly rotated) box room."""
    m.world_solids += walls(plan, height, labels)
    m.world_solids.append(floor_slab(plan, floor_axes(yaw, origin=plan[0])))
    m.world_solids.append(ceiling_slab(plan, height, floor_axes(yaw, origin=plan[0])))
    m.entities.append(volume_entity(volume_name, [volume_solid(plan, height)], volume_class))


# --------------------------------------------------------------------------------------------
# The scenes. Each returns (Map, expected samples [(name, mode)]).


def sample_name(origin):
    return "c%d_%d_%d" % tuple(int(math.trunc(c)) for c in origin)


def box_room():
    m = Map("box_room", "the default scene: a 512 x 384 x 256 box room with a mirror floor; one env_cubemap off "
                        "the centre with an axis-aligned parallax volume matching the room (aabb)")
    h = 256
    plan = rect(-256, -192, 256, 192)  # edges: south, east, north, west
    box_room_common(m, plan, h, 0, ["S", "E", "N", "W"], "room_volume", "Parallax_obb")
    sample = (-128, 64, 64)
    m.entities.append(cubemap(sample, "room_volume", size=8))
    m.entities += [light((0, 0, 224)), light((-160, 96, 200), "255 255 255 120"), light_environment((0, 0, 128))]
    m.entities.append(player_start((0, -160, 64), (0, 192, 0)))
    m.entities.append(camera("point_camera", "view_main", (0, -176, 160), (0, 96, 0)))
    m.entities.append(camera("point_camera", "view_corner", (232, -168, 192), (-96, 112, 0)))
    m.entities.append(camera("info_target", "view_sample", (-128, -112, 144), (-128, 128, 0)))
    return m, [(sample_name(sample), "aabb")]


def rotated_room():
    m = Map("rotated_room", "the box room turned 30 degrees about Z: the parallax volume is a box that is not "
                            "axis-aligned (obb)")
    h, yaw = 256, 30
    plan = transform_plan(rect(-256, -192, 256, 192), yaw)
    box_room_common(m, plan, h, yaw, ["S", "E", "N", "W"], "rotated_volume", "parallax_obb")
    sample = tuple(round(c) for c in rot2((-128, 64), yaw)) + (64,)
    m.entities.append(cubemap(sample, "rotated_volume"))
    m.entities += [light((0, 0, 224)), light(rot2((-160, 96), yaw) + (200,), "255 255 255 120")]
    local = lambda x, y, z: tuple(round(c) for c in rot2((x, y), yaw)) + (z,)
    m.entities.append(player_start(local(0, -160, 64), local(0, 192, 0)))
    m.entities.append(camera("point_camera", "view_main", local(0, -176, 160), local(0, 96, 0)))
    m.entities.append(camera("point_camera", "view_corner", local(232, -168, 192), local(-96, 112, 0)))
    m.entities.append(camera("info_target", "view_sample", local(-128, -112, 144), local(-128, 128, 0)))
    return m, [(sample_name(sample), "obb")]


def hex_room():
    m = Map("hex_room", "a hexagonal room (side 256, height 256): the volume is one convex 8-sided brush (convex)")
    h = 256
    plan = [(256 * math.cos(math.radians(a)), 256 * math.sin(math.radians(a))) for a in range(0, 360, 60)]
    labels = ["A", "B", "C", "D", "E", "F"]  # edge i runs from the corner at 60i degrees to 60(i+1)
    m.world_solids += walls(plan, h, labels)
    m.world_solids.append(floor_slab(plan, floor_axes(0, origin=(0, 0))))
    m.world_solids.append(ceiling_slab(plan, h, floor_axes(0, origin=(0, 0))))
    m.entities.append(volume_entity("hex_volume", [volume_solid(plan, h)]))
    sample = (80, -64, 64)
    m.entities.append(cubemap(sample, "hex_volume"))
    m.entities += [light((0, 0, 224)), light_spot((-64, 40, 200))]  # the spot: a pool of light on the floor
    m.entities.append(player_start((0, -180, 64), (0, 200, 0)))
    m.entities.append(camera("point_camera", "view_main", (0, -192, 160), (0, 96, 0)))
    m.entities.append(camera("point_camera", "view_corner", (-216, -24, 192), (128, 64, 0)))
    m.entities.append(camera("info_target", "view_sample", (80, -200, 144), (80, 160, 0)))
    return m, [(sample_name(sample), "convex")]


def l_room():
    m = Map("l_room", "an L-shaped room: the volume is three boxes whose shared faces coincide exactly and are "
                      "tools/toolsskip (concave)")
    h = 256
    # Corner box C, east arm E, north arm N; arms 256 wide, outer sides 640.
    plan = [(-320, -320), (320, -320), (320, -64), (-64, -64), (-64, 320), (-320, 320)]
    labels = ["A", "B", "C", "D", "E", "F"]
    corner, east, north = rect(-320, -320, -64, -64), rect(-64, -320, 320, -64), rect(-320, -64, -64, 320)
    m.world_solids += walls(plan, h, labels)
    axes = floor_axes(0, origin=(-320, -320))
    for piece in (corner, east, north):
        m.world_solids.append(floor_slab(piece, axes))
        m.world_solids.append(ceiling_slab(piece, h, axes))
    # rect() edges: 0 south (-y), 1 east (+x), 2 north (+y), 3 west (-x). Shared: C east = E west,
    # C north = N south.
    m.entities.append(volume_entity("l_volume", [volume_solid(corner, h, skip_edges=(1, 2)),
                                                 volume_solid(east, h, skip_edges=(3,)),
                                                 volume_solid(north, h, skip_edges=(0,))]))
    sample = (-208, -176, 64)
    m.entities.append(cubemap(sample, "l_volume"))
    m.entities += [light((-192, -192, 224)), light((160, -192, 200), "255 255 255 120"), light((-192, 160, 200), "255 255 255 120")]
    m.entities.append(player_start((-288, -288, 64), (0, 0, 0)))
    m.entities.append(camera("point_camera", "view_main", (-296, -296, 176), (96, -192, 0)))
    m.entities.append(camera("point_camera", "view_corner", (288, -296, 192), (-192, -192, 0)))
    m.entities.append(camera("info_target", "view_north_arm", (-192, -296, 176), (-192, 160, 0)))
    return m, [(sample_name(sample), "concave")]


def curved_corridor():
    m = Map("curved_corridor", "the dissertation's curved corridor: three straight segments turning 30 degrees at "
                               "a time, each with its own env_cubemap and box volume (obb)")
    width, h, length = 192, 192, 384
    yaws = [15, 45, 75]
    centre = [(-384.0, -384.0)]
    for yaw in yaws:
        centre.append(add(centre[-1], mul(direction(yaw), length)))
    rights = [(math.sin(math.radians(y)), -math.cos(math.radians(y))) for y in yaws]
    # Corner offsets along the centre line: square ends, mitred joints.
    offs = [rights[0]] + [mul(add(rights[i - 1], rights[i]), 1.0 / (1.0 + dot(rights[i - 1], rights[i])))
                          for i in range(1, len(yaws))] + [rights[-1]]
    right_side = [add(c, mul(o, width / 2)) for c, o in zip(centre, offs)]
    left_side = [add(c, mul(o, -width / 2)) for c, o in zip(centre, offs)]
    plan = right_side + left_side[::-1]
    # Edges: outer (right) walls 1 2 3, end cap B, inner (left) walls 6 5 4 walking back, start cap A.
    labels = ["1", "2", "3", "B", "6", "5", "4", "A"]
    m.world_solids += walls(plan, h, labels)
    expected = []
    for i, yaw in enumerate(yaws):
        piece = [right_side[i], right_side[i + 1], left_side[i + 1], left_side[i]]
        axes = floor_axes(yaw, origin=centre[i])
        m.world_solids.append(floor_slab(piece, axes))
        m.world_solids.append(ceiling_slab(piece, h, axes))
        # The segment's box: the corridor's width, and along it every corner of the segment.
        d = direction(yaw)
        along = [dot(sub(p, centre[i]), d) for p in piece]
        lo, hi = min(along), max(along)
        box = [add(centre[i], add(mul(d, a), mul(rights[i], s))) for a, s in
               ((lo, width / 2), (hi, width / 2), (hi, -width / 2), (lo, -width / 2))]
        name = "segment%d_volume" % (i + 1)
        m.entities.append(volume_entity(name, [volume_solid(box, h)], "cubemap_obb"))
        sample = tuple(round(c) for c in add(centre[i], mul(d, length / 2))) + (64,)
        m.entities.append(cubemap(sample, name))
        expected.append((sample_name(sample), "obb"))
        m.entities.append(light(add(centre[i], mul(d, length / 2)) + (176,), "255 244 224 160"))
    start = add(centre[0], mul(direction(yaws[0]), 32))
    m.entities.append(player_start(start + (64,), add(centre[1], mul(direction(yaws[1]), 96)) + (0,)))
    m.entities.append(camera("point_camera", "view_main", start + (144,), centre[1] + (0,)))
    mid = add(centre[1], mul(direction(yaws[1]), length / 2))
    m.entities.append(camera("point_camera", "view_corner", add(mid, mul(rights[1], 64)) + (160,), add(centre[2], mul(direction(yaws[2]), 192)) + (0,)))
    end = add(centre[3], mul(direction(yaws[2]), -32))
    m.entities.append(camera("info_target", "view_back", end + (144,), centre[2] + (0,)))
    return m, expected


def props_room():
    m = Map("props_room", "two 384 x 384 rooms joined by a doorway, each with its own env_cubemap and box volume; "
                          "a static sphere in the west room, a dynamic box and a static torus in the east room")
    h = 256
    plan = [(-384, -192), (0, -192), (384, -192), (384, 192), (0, 192), (-384, 192)]
    m.world_solids += walls(plan, h, ["S", "S", "E", "N", "N", "W"])
    west, east = rect(-384, -192, 0, 192), rect(0, -192, 384, 192)
    axes = floor_axes(0, origin=(-384, -192))
    for piece in (west, east):
        m.world_solids.append(floor_slab(piece, axes))
        m.world_solids.append(ceiling_slab(piece, h, axes))
    # The partition at x = 0 (16 thick) with a doorway 128 wide and 192 high: the west room's east
    # wall (E) and the east room's west wall (W). rect() edges: 0 -y, 1 +x, 2 +y, 3 -x.
    half, door_w, door_h = WALL / 2, 64, 192
    west_face = Face(wall_material("E"), *wall_axes((-half, -192), (-half, 192), h))
    east_face = Face(wall_material("W"), *wall_axes((half, 192), (half, -192), h))
    jamb = Face(CEILING, ((1, 0, 0), 0, 1), ((0, 0, -1), 0, 1))
    lintel_bottom = Face(CEILING, *floor_axes(0))
    m.world_solids.append(prism(rect(-half, -192, half, -door_w), 0, h, {"default": Face(NODRAW), 3: west_face, 1: east_face, 2: jamb}))
    m.world_solids.append(prism(rect(-half, door_w, half, 192), 0, h, {"default": Face(NODRAW), 3: west_face, 1: east_face, 0: jamb}))
    m.world_solids.append(prism(rect(-half, -door_w, half, door_w), door_h, h,
                                {"default": Face(NODRAW), 3: west_face, 1: east_face, "bottom": lintel_bottom}))
    m.entities.append(volume_entity("west_volume", [volume_solid(rect(-384, -192, -half, 192), h)]))
    m.entities.append(volume_entity("east_volume", [volume_solid(rect(half, -192, 384, 192), h)], "PARALLAX_OBB"))
    samples = [(-224, 64, 96), (224, -64, 96)]
    m.entities.append(cubemap(samples[0], "west_volume"))
    m.entities.append(cubemap(samples[1], "east_volume"))
    m.entities.append(Entity("prop_static", [("model", "models/parallax9/sphere.obj"), ("angles", "0 0 0"), ("skin", "0"),
                                             ("solid", "6"), ("modelscale", "1"), ("origin", "-128 -48 0")]))
    m.entities.append(Entity("prop_dynamic", [("targetname", "box_prop"), ("model", "models/parallax9/box.obj"),
                                              ("angles", "0 30 0"), ("DefaultAnim", ""), ("solid", "6"), ("skin", "0"),
                                              ("modelscale", "1"), ("origin", "160 48 0")]))
    m.entities.append(Entity("prop_static", [("model", "models/parallax9/torus.obj"), ("angles", "0 45 90"), ("skin", "0"),
                                             ("solid", "6"), ("modelscale", "1"), ("origin", "96 -112 44")]))
    m.entities += [light((-192, 0, 224)), light((192, 0, 224)), light_environment((0, 0, 128))]
    m.entities.append(player_start((-200, -160, 64), (-200, 192, 0)))
    m.entities.append(camera("point_camera", "view_main", (-320, -168, 160), (-128, -48, 24)))
    m.entities.append(camera("point_camera", "view_corner", (360, 168, 176), (128, -48, 32)))
    m.entities.append(camera("info_target", "view_door", (-368, 0, 144), (384, 0, 48)))
    m.entities.append(camera("info_target", "view_sphere", (-128, -176, 96), (-128, -48, 40)))
    m.entities.append(camera("info_target", "view_box", (296, -168, 144), (160, 48, 32)))
    return m, [(sample_name(samples[0]), "aabb"), (sample_name(samples[1]), "aabb")]


def two_rooms():
    m = Map("two_rooms", "a 512 x 512 x 256 square room and a 640 x 384 x 192 hall sharing a wall with a 256-wide "
                         "doorway, on one continuous mirror floor; one env_cubemap and box volume per room (aabb), the "
                         "influences the volumes grown by a 96-unit blend distance, so they overlap across the doorway; a "
                         "dynamic chrome sphere to be moved through the doorway")
    ha, hb = 256, 192
    room_a, room_b = rect(0, 0, 512, 512), rect(528, 64, 1168, 448)  # rect() edges: 0 -y, 1 +x, 2 +y, 3 -x
    # The square room: the mitred ring of walls() without its east wall (the shared wall below).
    m.world_solids += [w for i, w in enumerate(walls(room_a, ha, ["S", "E", "N", "W"])) if i != 1]
    # The hall: south (A), east end (B) and north (C) walls, mitred at the east corners and ending
    # square against the shared wall at x = 528. Those on the floor slab stand on it (z = 0); the east
    # wall, beyond the slab, reaches down to z = -16 like every other wall.
    x0, y0, x1, y1 = room_b[0][0], room_b[0][1], room_b[2][0], room_b[2][1]
    top_b = hb + WALL
    m.world_solids.append(prism([(x0, y0 - WALL), (x1 + WALL, y0 - WALL), (x1, y0), (x0, y0)], 0, top_b,
                                {"default": Face(NODRAW), 2: Face(wall_material("A"), *wall_axes((x0, y0), (x1, y0), hb))}))
    m.world_solids.append(prism([(x1, y0), (x1 + WALL, y0 - WALL), (x1 + WALL, y1 + WALL), (x1, y1)], -WALL, top_b,
                                {"default": Face(NODRAW), 3: Face(wall_material("B"), *wall_axes((x1, y0), (x1, y1), hb))}))
    m.world_solids.append(prism([(x0, y1), (x1, y1), (x1 + WALL, y1 + WALL), (x0, y1 + WALL)], 0, top_b,
                                {"default": Face(NODRAW), 0: Face(wall_material("C"), *wall_axes((x1, y1), (x0, y1), hb))}))
    # The shared wall x in [512, 528], 16 thick, up to the square room's walls' top (it also closes the
    # hall above its lower ceiling), with a doorway y in [128, 384], z in [0, 160]: two jambs (mitred
    # into the square room's S and N walls) and a lintel. Its west face is the square room's east wall
    # (E), its east face the hall's west wall (D); the jambs' doorway faces and the lintel's underside
    # are plain.
    door_y0, door_y1, door_h = 128, 384, 160
    top_a = ha + WALL
    west_face = Face(wall_material("E"), *wall_axes((512, 0), (512, 512), ha))
    east_face = Face(wall_material("D"), *wall_axes((x0, y1), (x0, y0), hb))
    jamb = Face(CEILING, ((1, 0, 0), 0, 1), ((0, 0, -1), 0, 1))
    m.world_solids.append(prism([(512, 0), (528, -WALL), (528, door_y0), (512, door_y0)], 0, top_a,
                                {"default": Face(NODRAW), 1: east_face, 2: jamb, 3: west_face}))
    m.world_solids.append(prism([(512, door_y1), (528, door_y1), (528, 512 + WALL), (512, 512)], 0, top_a,
                                {"default": Face(NODRAW), 0: jamb, 1: east_face, 3: west_face}))
    m.world_solids.append(prism(rect(512, door_y0, 528, door_y1), door_h, top_a,
                                {"default": Face(NODRAW), 1: east_face, 3: west_face, "bottom": Face(CEILING, *floor_axes(0))}))
    # One floor slab under both rooms, the shared wall and the doorway (the bounding rectangle; the
    # shared wall and the hall's side walls stand on it), one visible top face; a ceiling slab per room.
    axes = floor_axes(0, origin=(0, 0))
    m.world_solids.append(floor_slab(rect(0, 0, x1, 512), axes))
    m.world_solids.append(ceiling_slab(room_a, ha, axes))
    m.world_solids.append(ceiling_slab(room_b, hb, axes))
    m.entities.append(volume_entity("room_a_volume", [volume_solid(room_a, ha)]))
    m.entities.append(volume_entity("room_b_volume", [volume_solid(room_b, hb)], "Parallax_obb"))
    samples = [(256, 256, 128), (848, 256, 96)]
    # Each sample's influence is its volume grown by its blend distance (docs/blending.md): the two
    # overlap by 176 units across the 16-unit doorway, and the hall's, the smaller, blends first.
    m.entities.append(cubemap(samples[0], "room_a_volume", extra=[("influence", "none"), ("blenddistance", "96")]))
    m.entities.append(cubemap(samples[1], "room_b_volume", extra=[("influence", "none"), ("blenddistance", "96")]))
    # The chrome sphere (radius 40, resting on its origin: centre 40 above it) to be moved from
    # (160 256 64) to (1000 256 64): y in [216, 296] and z in [64, 144] clear the doorway. It rests
    # at the path's start, clear of sample A (inside it, the sample's cubemap would see only its
    # back faces).
    m.entities.append(Entity("prop_dynamic", [("targetname", "mover"), ("model", "models/parallax9/sphere.obj"),
                                              ("angles", "0 0 0"), ("DefaultAnim", ""), ("solid", "6"), ("skin", "0"),
                                              ("modelscale", "1"), ("origin", "160 256 64")]))
    # The lamps light without distance falloff (_constant_attn 1, a Source light's own keys), so the
    # rooms are lit evenly, as this scene was drawn: VRAD's default 1/d^2 from lamps 32 and 24 units
    # under the ceilings leaves hot spots whose reflections outshine the doorway band it is for.
    m.entities += [even_light((256, 256, 224)), even_light((848, 256, 168), "255 244 224 200"), light_environment((128, 128, 128))]
    m.entities.append(player_start((96, 128, 64), (848, 256, 64)))
    m.entities.append(camera("point_camera", "two_rooms_camera", (192, 112, 176), (800, 280, 24)))
    m.entities.append(camera("info_target", "view_hall", (1136, 416, 160), (384, 192, 40)))
    # view_main, the view every bundled scene has (tradeoff's and demo's default): the doorway
    # seen from the square room, as two_rooms_camera.
    m.entities.append(camera("point_camera", "view_main", (192, 112, 176), (800, 280, 24)))
    return m, [(sample_name(samples[0]), "aabb"), (sample_name(samples[1]), "aabb")]


def materials_room():
    m = Map("materials_room", "the box room with its floor in four reflective materials, one per quadrant (issue 26): "
                              "$envmapmask tiles whose grout does not shine (south-west), $basealphaenvmapmask painted "
                              "metal (south-east), $fresnelreflection (north-east), $envmapcontrast and $envmapsaturation "
                              "(north-west); a sphere whose VertexLitGeneric $envmapmask reflects in stripes; the west wall "
                              "reflects through a rippled $bumpmap; a WorldVertexTransition displacement mound in the "
                              "north-west corner, blended from one texture to the other along its diagonal")
    h = 256
    plan = rect(-256, -192, 256, 192)
    m.world_solids += walls(plan, h, ["S", "E", "N", "WB"])  # WB: the W wall with a bumped reflection
    axes = floor_axes(0, origin=plan[0])
    for piece, material in ((rect(-256, -192, 0, 0), FLOOR_TILES), (rect(0, -192, 256, 0), FLOOR_PAINTED),
                            (rect(0, 0, 256, 192), FLOOR_FRESNEL), (rect(-256, 0, 0, 192), FLOOR_GREY)):
        m.world_solids.append(prism(piece, -WALL, 0, {"default": Face(NODRAW), "top": Face(material, *axes)}))
    m.world_solids.append(ceiling_slab(plan, h, axes))
    # The WorldVertexTransition mound: a power-2 displacement on a 4-unit slab, its alpha 0 at the
    # corner (-240, 184) and 255 at (-80, 72), a 24-unit hill at its centre.
    mound = Displacement(2, (-240, 184, 4), lambda r, c: 24 if (r, c) == (2, 2) else 12 if 1 <= r <= 3 and 1 <= c <= 3 else 0,
                         lambda r, c: 255 * (r + c) / 8)
    m.world_solids.append(prism(rect(-240, 72, -80, 184), 0, 4, {"default": Face(NODRAW), "top": Face(BLEND_PATCH, *axes, dispinfo=mound)}))
    m.entities.append(volume_entity("room_volume", [volume_solid(plan, h)]))
    sample = (-64, 64, 64)
    m.entities.append(cubemap(sample, "room_volume", size=8))
    m.entities.append(Entity("prop_static", [("model", "models/parallax9/sphere_striped.obj"), ("angles", "0 0 0"), ("skin", "0"),
                                             ("solid", "6"), ("modelscale", "1"), ("origin", "0 0 0")]))
    m.entities += [light((0, 0, 224)), light((-160, 96, 200), "255 255 255 120")]
    m.entities.append(player_start((0, -160, 64), (0, 192, 0)))
    m.entities.append(camera("point_camera", "view_main", (0, -184, 176), (0, 48, 0)))
    m.entities.append(camera("info_target", "view_grazing", (-240, -176, 40), (200, 160, 0)))
    return m, [(sample_name(sample), "aabb")]


def split_rooms():
    m = Map("split_rooms", "Source's usual case for blending: a 512 x 512 x 256 square room and a 640 x 384 x 192 hall "
                           "sharing a wall with a 256-wide doorway, each room on its own mirror floor, the floors meeting "
                           "in the middle of the doorway; one env_cubemap and box volume per room (aabb), the influences "
                           "the volumes grown by a 96-unit blend distance, overlapping across the doorway; a "
                           "dynamic chrome sphere to be moved through the doorway")
    ha, hb = 256, 192
    room_a, room_b = rect(0, 0, 512, 512), rect(528, 64, 1168, 448)  # rect() edges: 0 -y, 1 +x, 2 +y, 3 -x
    # The walls as two_rooms' (the square room's ring without its east wall, the hall's three walls,
    # the shared wall with its doorway y in [128, 384], z in [0, 160]).
    m.world_solids += [w for i, w in enumerate(walls(room_a, ha, ["S", "E", "N", "W"])) if i != 1]
    x0, y0, x1, y1 = room_b[0][0], room_b[0][1], room_b[2][0], room_b[2][1]
    top_b = hb + WALL
    m.world_solids.append(prism([(x0, y0 - WALL), (x1 + WALL, y0 - WALL), (x1, y0), (x0, y0)], 0, top_b,
                                {"default": Face(NODRAW), 2: Face(wall_material("A"), *wall_axes((x0, y0), (x1, y0), hb))}))
    m.world_solids.append(prism([(x1, y0), (x1 + WALL, y0 - WALL), (x1 + WALL, y1 + WALL), (x1, y1)], -WALL, top_b,
                                {"default": Face(NODRAW), 3: Face(wall_material("B"), *wall_axes((x1, y0), (x1, y1), hb))}))
    m.world_solids.append(prism([(x0, y1), (x1, y1), (x1 + WALL, y1 + WALL), (x0, y1 + WALL)], 0, top_b,
                                {"default": Face(NODRAW), 0: Face(wall_material("C"), *wall_axes((x1, y1), (x0, y1), hb))}))
    door_y0, door_y1, door_h = 128, 384, 160
    top_a = ha + WALL
    west_face = Face(wall_material("E"), *wall_axes((512, 0), (512, 512), ha))
    east_face = Face(wall_material("D"), *wall_axes((x0, y1), (x0, y0), hb))
    jamb = Face(CEILING, ((1, 0, 0), 0, 1), ((0, 0, -1), 0, 1))
    m.world_solids.append(prism([(512, 0), (528, -WALL), (528, door_y0), (512, door_y0)], 0, top_a,
                                {"default": Face(NODRAW), 1: east_face, 2: jamb, 3: west_face}))
    m.world_solids.append(prism([(512, door_y1), (528, door_y1), (528, 512 + WALL), (512, 512)], 0, top_a,
                                {"default": Face(NODRAW), 0: jamb, 1: east_face, 3: west_face}))
    m.world_solids.append(prism(rect(512, door_y0, 528, door_y1), door_h, top_a,
                                {"default": Face(NODRAW), 1: east_face, 3: west_face, "bottom": Face(CEILING, *floor_axes(0))}))
    # Each room its own floor slab, meeting at x = 520 in the middle of the doorway: the square
    # room's under it and the west half of the shared wall, the hall's under the east half and under
    # its side walls, so the compiler gives each floor its own room's sample and the sample changes
    # in the doorway. A ceiling slab per room.
    axes = floor_axes(0, origin=(0, 0))
    m.world_solids.append(floor_slab(rect(0, 0, 520, 512), axes))
    m.world_solids.append(floor_slab(rect(520, y0 - WALL, x1, y1 + WALL), axes))
    m.world_solids.append(ceiling_slab(room_a, ha, axes))
    m.world_solids.append(ceiling_slab(room_b, hb, axes))
    m.entities.append(volume_entity("room_a_volume", [volume_solid(room_a, ha)]))
    m.entities.append(volume_entity("room_b_volume", [volume_solid(room_b, hb)], "Parallax_obb"))
    samples = [(256, 256, 128), (848, 256, 96)]
    # Influences: as two_rooms', the volumes grown by a 96-unit blend distance, overlapping by 176
    # units across the 16-unit doorway; the hall's, the smaller, blends first.
    m.entities.append(cubemap(samples[0], "room_a_volume", extra=[("influence", "none"), ("blenddistance", "96")]))
    m.entities.append(cubemap(samples[1], "room_b_volume", extra=[("influence", "none"), ("blenddistance", "96")]))
    # The chrome sphere moved from (160 256 64) to (1000 256 64), as in two_rooms.
    m.entities.append(Entity("prop_dynamic", [("targetname", "mover"), ("model", "models/parallax9/sphere.obj"),
                                              ("angles", "0 0 0"), ("DefaultAnim", ""), ("solid", "6"), ("skin", "0"),
                                              ("modelscale", "1"), ("origin", "160 256 64")]))
    m.entities += [even_light((256, 256, 224)), even_light((848, 256, 168), "255 244 224 200"), light_environment((128, 128, 128))]
    m.entities.append(player_start((96, 128, 64), (848, 256, 64)))
    # view_main: the doorway from the square room, both floors in view; view_hall: from the hall's
    # far corner back through the doorway.
    m.entities.append(camera("point_camera", "view_main", (192, 112, 176), (800, 280, 24)))
    m.entities.append(camera("info_target", "view_hall", (1136, 416, 160), (384, 192, 40)))
    return m, [(sample_name(samples[0]), "aabb"), (sample_name(samples[1]), "aabb")]


SCENES = [box_room, rotated_room, hex_room, l_room, curved_corridor, props_room, two_rooms, split_rooms, materials_room]

# --------------------------------------------------------------------------------------------
# Textures: PNG (zlib + struct) drawn with a tiny built-in 5x7 bitmap font.

FONT = {
    "A": [".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"],
    "B": ["####.", "#...#", "#...#", "####.", "#...#", "#...#", "####."],
    "C": [".###.", "#...#", "#....", "#....", "#....", "#...#", ".###."],
    "D": ["####.", "#...#", "#...#", "#...#", "#...#", "#...#", "####."],
    "E": ["#####", "#....", "#....", "####.", "#....", "#....", "#####"],
    "F": ["#####", "#....", "#....", "####.", "#....", "#....", "#...."],
    "N": ["#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#"],
    "S": [".####", "#....", "#....", ".###.", "....#", "....#", "####."],
    "W": ["#...#", "#...#", "#...#", "#.#.#", "#.#.#", "##.##", "#...#"],
    "1": ["..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."],
    "2": [".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"],
    "3": ["####.", "....#", "....#", ".###.", "....#", "....#", "####."],
    "4": ["...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."],
    "5": ["#####", "#....", "####.", "....#", "....#", "#...#", ".###."],
    "6": ["..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."],
}

# Wall colours: distinct hues, mid brightness so reflections in the floor stay readable.
WALL_COLOURS = {
    "N": (170, 60, 55), "E": (60, 140, 70), "S": (55, 85, 165), "W": (185, 150, 50),
    "A": (160, 70, 140), "B": (60, 145, 150), "C": (190, 110, 50), "D": (110, 90, 170),
    "F": (140, 150, 60),
    "1": (170, 75, 60), "2": (70, 140, 90), "3": (70, 95, 170), "4": (175, 130, 60), "5": (120, 120, 125), "6": (150, 55, 85),
}


class Image:
    def __init__(self, w, h, colour):
        self.w, self.h = w, h
        self.px = [list(colour) * w for _ in range(h)]

    def set(self, x, y, c):
        if 0 <= x < self.w and 0 <= y < self.h:
            self.px[y][3 * x:3 * x + 3] = c

    def fill_rect(self, x0, y0, x1, y1, c):
        x0, y0, x1, y1 = max(0, x0), max(0, y0), min(self.w, x1), min(self.h, y1)
        for y in range(y0, y1):
            self.px[y][3 * x0:3 * x1] = list(c) * (x1 - x0)

    def fill_polygon(self, poly, c):
        ys = [p[1] for p in poly]
        for y in range(max(0, int(min(ys))), min(self.h, int(math.ceil(max(ys))))):
            yc = y + 0.5
            xs = []
            for i in range(len(poly)):
                (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % len(poly)]
                if (y0 <= yc < y1) or (y1 <= yc < y0):
                    xs.append(x0 + (yc - y0) * (x1 - x0) / (y1 - y0))
            xs.sort()
            for k in range(0, len(xs) - 1, 2):
                a, b = int(math.ceil(xs[k] - 0.5)), int(math.floor(xs[k + 1] - 0.5))
                if b >= a:
                    self.fill_rect(a, y, b + 1, y + 1, c)

    def glyph(self, ch, cx, cy, cell, colour, outline, border=4):
        rows = FONT[ch]
        x0, y0 = cx - 5 * cell // 2, cy - 7 * cell // 2
        for pass_colour, grow in ((outline, border), (colour, 0)):
            for r, row in enumerate(rows):
                for c, bit in enumerate(row):
                    if bit == "#":
                        self.fill_rect(x0 + c * cell - grow, y0 + r * cell - grow, x0 + (c + 1) * cell + grow,
                                       y0 + (r + 1) * cell + grow, pass_colour)

    def png(self, path, alpha=None):
        """RGB, or RGBA with `alpha` rows of 0..255 values."""
        if alpha is None:
            raw = b"".join(b"\x00" + bytes(row) for row in self.px)
        else:
            raw = b"".join(b"\x00" + bytes(v for x in range(self.w) for v in row[3 * x:3 * x + 3] + [a[x]])
                           for row, a in zip(self.px, alpha))

        def chunk(tag, data):
            return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

        data = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", self.w, self.h, 8, 2 if alpha is None else 6, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as f:
            f.write(data)


def shade(c, k):
    return tuple(max(0, min(255, int(round(x * k)))) for x in c)


def arrow_up(img, x, y, w, h, c):
    """An arrow pointing to the image top (v = 0) in the box (x, y, w, h)."""
    img.fill_polygon([(x + w / 2, y), (x + w, y + h * 0.45), (x + w * 0.66, y + h * 0.45), (x + w * 0.66, y + h),
                      (x + w * 0.34, y + h), (x + w * 0.34, y + h * 0.45), (x, y + h * 0.45)], c)


def arrow_right(img, x, y, w, h, c):
    """An arrow pointing to +u (image right)."""
    img.fill_polygon([(x + w, y + h / 2), (x + w * 0.55, y + h), (x + w * 0.55, y + h * 0.66), (x, y + h * 0.66),
                      (x, y + h * 0.34), (x + w * 0.55, y + h * 0.34), (x + w * 0.55, y)], c)


def wall_texture(label):
    base = WALL_COLOURS[label]
    img = Image(256, 256, base)
    dark, light_ = shade(base, 0.45), (245, 245, 240)
    # Frame: a dark border so tile edges show; the top edge thicker than the bottom.
    img.fill_rect(0, 0, 256, 10, dark)
    img.fill_rect(0, 252, 256, 256, dark)
    img.fill_rect(0, 0, 4, 256, dark)
    img.fill_rect(252, 0, 256, 256, dark)
    # Diagonal stripes along the bottom ("////" reads "\\\\" when mirrored left-right).
    for y in range(206, 244):
        for x in range(4, 252):
            if ((x + y) // 12) % 2 == 0:
                img.set(x, y, light_)
            else:
                img.set(x, y, dark)
    # Arrows: up (top-left) and right (top-right): a flip in either direction shows.
    arrow_up(img, 16, 20, 36, 52, light_)
    arrow_right(img, 196, 28, 48, 34, light_)
    img.glyph(label, 128, 112, 20, light_, (20, 20, 20), border=5)
    return img


def floor_texture():
    base, alt = (46, 48, 54), (58, 60, 66)
    img = Image(256, 256, base)
    for cy in range(8):
        for cx in range(8):
            if (cx + cy) % 2:
                img.fill_rect(cx * 32, cy * 32, cx * 32 + 32, cy * 32 + 32, alt)
    line, major = (120, 122, 130), (175, 175, 185)
    for k in range(0, 256, 32):
        img.fill_rect(k, 0, k + 2, 256, line)
        img.fill_rect(0, k, 256, k + 2, line)
    for k in (0, 128):
        img.fill_rect(k, 0, k + 4, 256, major)
        img.fill_rect(0, k, 256, k + 4, major)
    # A small arrow in the first cell pointing to +u, and one pointing to -v (north in top view).
    arrow_right(img, 40, 44, 20, 12, major)
    arrow_up(img, 12, 36, 12, 20, major)
    return img


def tiles_mask_texture():
    """White tiles, black grout on the floor texture's 32-texel grid: only the tiles reflect."""
    img = Image(256, 256, (255, 255, 255))
    for k in range(0, 256, 32):
        img.fill_rect(k, 0, k + 4, 256, (0, 0, 0))
        img.fill_rect(0, k, 256, k + 4, (0, 0, 0))
    return img


def painted_metal_texture():
    """Painted patches (alpha 255: no reflection under $basealphaenvmapmask, which inverts the
    alpha) on bare metal (alpha 0: a full reflection; its colour is black once the loader
    associates the alpha)."""
    img = Image(256, 256, (90, 92, 98))
    alpha = [[0] * 256 for _ in range(256)]
    for x0, y0, x1, y1, c in ((16, 16, 112, 80, (200, 90, 40)), (144, 40, 240, 120, (60, 140, 70)),
                              (40, 144, 136, 232, (55, 85, 165)), (168, 168, 232, 240, (190, 160, 50))):
        img.fill_rect(x0, y0, x1, y1, c)
        for y in range(y0, y1):
            alpha[y][x0:x1] = [255] * (x1 - x0)
    return img, alpha


def ripples_normal_texture():
    """A normal map of ripples across u (height 3 sin(2 pi x / 32) texels): the slope tilts the
    normal along u by up to about 30 degrees; encoded (n + 1) / 2, DirectX style as Source's."""
    img = Image(256, 256, (128, 128, 255))
    for x in range(256):
        slope = 3 * 2 * math.pi / 32 * math.cos(2 * math.pi * (x + 0.5) / 32)
        n = norm((-slope, 0.0, 1.0))
        c = [int(round((k + 1) / 2 * 255)) for k in n]
        img.fill_rect(x, 0, x + 1, 256, c)
    return img


def stripes_mask_texture():
    """Horizontal stripes for the sphere's VertexLitGeneric $envmapmask (read at the base uv)."""
    img = Image(64, 64, (0, 0, 0))
    for k in range(0, 64, 16):
        img.fill_rect(0, k, 64, k + 8, (255, 255, 255))
    return img


def blend_first_texture():
    """WorldVertexTransition's $basetexture: green with darker 8-texel squares."""
    img = Image(64, 64, (70, 130, 50))
    for y in range(0, 64, 16):
        for x in range(0, 64, 16):
            img.fill_rect(x, y, x + 8, y + 8, (45, 95, 35))
    return img


def blend_second_texture():
    """Its $basetexture2: warm grey with light diagonal streaks."""
    img = Image(64, 64, (150, 130, 110))
    for k in range(0, 64, 16):
        for i in range(64):
            img.set((i + k) % 64, i, (205, 190, 170))
    return img


def ceiling_texture():
    img = Image(256, 256, (196, 196, 190))
    for k in (0, 128):
        img.fill_rect(k, 0, k + 2, 256, (176, 176, 170))
        img.fill_rect(0, k, 256, k + 2, (176, 176, 170))
    return img


def tool_texture(colour):
    img = Image(64, 64, colour)
    for y in range(64):
        for x in range(64):
            if ((x + y) // 8) % 4 == 0:
                img.set(x, y, shade(colour, 0.6))
    return img


def prop_sphere_texture():
    img = Image(128, 128, (70, 72, 80))
    for k in range(0, 128, 16):
        img.fill_rect(k, 0, k + 2, 128, (150, 150, 160))
    for k in range(0, 128, 16):
        img.fill_rect(0, k, 128, k + 2, (110, 110, 120))
    img.fill_rect(0, 60, 128, 68, (200, 60, 50))  # the equator
    return img


def prop_box_texture():
    img = Image(128, 128, (200, 120, 40))
    img.fill_rect(0, 0, 128, 6, (60, 35, 10))
    img.fill_rect(0, 122, 128, 128, (60, 35, 10))
    img.fill_rect(0, 0, 6, 128, (60, 35, 10))
    img.fill_rect(122, 0, 128, 128, (60, 35, 10))
    arrow_up(img, 20, 20, 30, 44, (250, 240, 220))
    arrow_right(img, 60, 70, 48, 30, (250, 240, 220))
    return img


def prop_torus_texture():
    img = Image(128, 128, (60, 120, 160))
    for y in range(128):
        for x in range(128):
            if (x // 16) % 2 == 0:
                img.set(x, y, (220, 220, 225))
    return img


# The 2D sky every map's worldspawn names ("skyname" "sky_day01_01", Hammer's default): six faces
# skybox/sky_day01_01{rt,lf,bk,ft,up,dn} (docs/entities.md "Sky"). The side faces are a horizon
# gradient with their compass letter (rt is +X, east; bk +Y, north), up a zenith blue, dn the
# ground; each has the wall textures' arrows (image top and +u) so a turned face shows.
SKY_FACES = (("rt", "E"), ("lf", "W"), ("bk", "N"), ("ft", "S"), ("up", None), ("dn", None))


def sky_texture(suffix, label):
    img = Image(128, 128, (0, 0, 0))
    for y in range(128):
        k = y / 127.0
        if suffix == "up":
            c = (70, 110, 190)
        elif suffix == "dn":
            c = (72, 64, 52)
        else:  # zenith blue at the top to a pale horizon at the bottom
            c = (int(round(70 + 120 * k)), int(round(110 + 100 * k)), int(round(190 + 40 * k)))
        img.fill_rect(0, y, 128, y + 1, c)
    light_ = (245, 245, 240)
    arrow_up(img, 8, 10, 18, 26, light_)
    arrow_right(img, 98, 14, 24, 17, light_)
    if label is not None:
        img.glyph(label, 64, 64, 10, light_, (20, 20, 20), border=3)
    return img


# --------------------------------------------------------------------------------------------
# Materials (VMT)

def vmt(shader, keys):
    lines = ['"%s"' % shader, "{"]
    for k, v in keys:
        lines.append('\t"%s" "%s"' % (k, v))
    lines.append("}")
    return "// Generated by %s.\n" % GENERATOR + "\n".join(lines) + "\n"


def write_text(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="\n") as f:
        f.write(text)


WALL_LABELS = ["N", "E", "S", "W", "A", "B", "C", "D", "F", "1", "2", "3", "4", "5", "6"]


def write_materials():
    mat = os.path.join(GAME, "materials")
    for label in WALL_LABELS:
        name = "wall_%s" % label.lower()
        wall_texture(label).png(os.path.join(mat, "parallax9", name + ".png"))
        write_text(os.path.join(mat, "parallax9", name + ".vmt"),
                   vmt("LightmappedGeneric", [("$basetexture", "parallax9/" + name), ("$surfaceprop", "concrete")]))
    floor_texture().png(os.path.join(mat, "parallax9", "floor_mirror.png"))
    write_text(os.path.join(mat, "parallax9", "floor_mirror.vmt"),
               vmt("LightmappedGeneric", [("$basetexture", "parallax9/floor_mirror"), ("$envmap", "env_cubemap"),
                                          ("$envmaptint", "[.6 .6 .6]"), ("$surfaceprop", "tile")]))
    tiles_mask_texture().png(os.path.join(mat, "parallax9", "tiles_mask.png"))
    painted, painted_alpha = painted_metal_texture()
    painted.png(os.path.join(mat, "parallax9", "painted_metal.png"), painted_alpha)
    stripes_mask_texture().png(os.path.join(mat, "parallax9", "stripes_mask.png"))
    ripples_normal_texture().png(os.path.join(mat, "parallax9", "ripples_normal.png"))
    write_text(os.path.join(mat, "parallax9", "wall_wb.vmt"),
               vmt("LightmappedGeneric", [("$basetexture", "parallax9/wall_w"), ("$envmap", "env_cubemap"),
                                          ("$bumpmap", "parallax9/ripples_normal"), ("$envmaptint", "[.5 .5 .5]"),
                                          ("$surfaceprop", "metal")]))
    floor = [("$basetexture", "parallax9/floor_mirror"), ("$envmap", "env_cubemap")]
    for name, keys in (("floor_tiles", floor + [("$envmapmask", "parallax9/tiles_mask"), ("$envmaptint", "[.8 .8 .8]")]),
                       ("floor_painted", [("$basetexture", "parallax9/painted_metal"), ("$envmap", "env_cubemap"),
                                          ("$basealphaenvmapmask", "1"), ("$envmaptint", "[.8 .8 .8]")]),
                       ("floor_fresnel", floor + [("$fresnelreflection", ".1")]),
                       ("floor_grey", floor + [("$envmaptint", "[.8 .8 .8]"), ("$envmapcontrast", ".5"), ("$envmapsaturation", "0")])):
        write_text(os.path.join(mat, "parallax9", name + ".vmt"), vmt("LightmappedGeneric", keys + [("$surfaceprop", "metal")]))
    blend_first_texture().png(os.path.join(mat, "parallax9", "blend_grass.png"))
    blend_second_texture().png(os.path.join(mat, "parallax9", "blend_rock.png"))
    write_text(os.path.join(mat, "parallax9", "blend_patch.vmt"),
               vmt("WorldVertexTransition", [("$basetexture", "parallax9/blend_grass"), ("$basetexture2", "parallax9/blend_rock"),
                                             ("$envmap", "env_cubemap"), ("$envmaptint", "[.25 .25 .25]"), ("$surfaceprop", "dirt")]))
    write_text(os.path.join(mat, "parallax9", "prop_striped.vmt"),
               vmt("VertexLitGeneric", [("$basetexture", "parallax9/prop_sphere"), ("$envmap", "env_cubemap"),
                                        ("$envmapmask", "parallax9/stripes_mask"), ("$envmaptint", "[.8 .8 .8]"),
                                        ("$surfaceprop", "metal")]))
    ceiling_texture().png(os.path.join(mat, "parallax9", "ceiling.png"))
    write_text(os.path.join(mat, "parallax9", "ceiling.vmt"),
               vmt("LightmappedGeneric", [("$basetexture", "parallax9/ceiling"), ("$surfaceprop", "plaster")]))
    for name, texture, tint in (("prop_sphere", prop_sphere_texture(), "[.8 .8 .8]"), ("prop_box", prop_box_texture(), "[.4 .4 .4]"),
                                ("prop_torus", prop_torus_texture(), "[.5 .5 .5]")):
        texture.png(os.path.join(mat, "parallax9", name + ".png"))
        write_text(os.path.join(mat, "parallax9", name + ".vmt"),
                   vmt("VertexLitGeneric", [("$basetexture", "parallax9/" + name), ("$envmap", "env_cubemap"),
                                            ("$envmaptint", tint), ("$surfaceprop", "metal")]))
    for suffix, label in SKY_FACES:
        name = "sky_day01_01" + suffix
        sky_texture(suffix, label).png(os.path.join(mat, "skybox", name + ".png"))
        write_text(os.path.join(mat, "skybox", name + ".vmt"), vmt("Sky", [("$basetexture", "skybox/" + name), ("$nofog", "1")]))
    for name, colour, keys in (("toolsnodraw", (220, 200, 40), [("%compilenodraw", "1")]),
                               ("toolsskip", (200, 60, 200), [("%compilenodraw", "1"), ("%compileskip", "1")]),
                               ("toolstrigger", (230, 130, 30), [("%compiletrigger", "1"), ("%compilenodraw", "1")])):
        tool_texture(colour).png(os.path.join(mat, "tools", name + ".png"))
        write_text(os.path.join(mat, "tools", name + ".vmt"),
                   vmt("LightmappedGeneric", [("$basetexture", "tools/" + name)] + keys))


# --------------------------------------------------------------------------------------------
# Models (OBJ, Source model space: X forward, Y left, Z up, units; counter-clockwise front faces)

def obj_text(name, comment, material, verts, faces):
    lines = ["# %s.obj: %s" % (name, comment),
             "# Generated by %s. Source units, Z up (X forward, Y left); faces counter-clockwise seen from outside;" % GENERATOR,
             "# texture coordinates follow OBJ (v = 0 at the bottom of the image).",
             "mtllib parallax9.mtl", "o %s" % name]
    for p, n, t in verts:
        lines.append("v %s" % vec(p))
    for p, n, t in verts:
        lines.append("vt %s %s" % (num(t[0]), num(t[1])))
    for p, n, t in verts:
        lines.append("vn %s" % vec(n))
    lines.append("usemtl %s" % material)
    lines.append("s 1")
    for f in faces:
        lines.append("f " + " ".join("%d/%d/%d" % (i + 1, i + 1, i + 1) for i in f))
    return "\n".join(lines) + "\n"


def check_ccw(verts, faces):
    for f in faces:
        a, b, c = (verts[i][0] for i in f[:3])
        n = cross(sub(b, a), sub(c, a))
        if dot(n, n) > 1e-12:
            assert dot(n, verts[f[0]][1]) > 0, "face %s is not counter-clockwise" % (f,)


def sphere_model(radius=40.0, segments=32, rings=16):
    verts, faces = [], []
    for i in range(rings + 1):
        theta = math.pi * i / rings  # 0 at the top pole
        for j in range(segments + 1):
            phi = 2 * math.pi * j / segments
            n = (math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta))
            verts.append(((n[0] * radius, n[1] * radius, n[2] * radius + radius), n, (j / segments, 1 - i / rings)))
    row = segments + 1
    for i in range(rings):
        for j in range(segments):
            a, b, c, d = i * row + j, i * row + j + 1, (i + 1) * row + j + 1, (i + 1) * row + j
            if i != 0:
                faces.append((a, d, c))
            if i != rings - 1:
                faces.append((a, c, b))
    check_ccw(verts, faces)
    return verts, faces


def box_model(half=32.0, height=64.0):
    verts, faces = [], []
    for axis in range(3):
        for sign in (1, -1):
            n = [0, 0, 0]
            n[axis] = sign
            u_axis = [(0, 1, 0), (1, 0, 0), (1, 0, 0)][axis]
            u = tuple(x * (sign if axis != 1 else -sign) for x in u_axis)
            v = cross(tuple(n), u)  # (u, v, n) right-handed: counter-clockwise seen from outside
            base = len(verts)
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = tuple(half * (n[k] + du * u[k] + dv * v[k]) for k in range(3))
                p = (p[0], p[1], p[2] + height / 2)  # the bottom at z = 0
                verts.append((p, tuple(n), ((du + 1) / 2, (dv + 1) / 2)))
            faces += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    check_ccw(verts, faces)
    return verts, faces


def torus_model(major=32.0, minor=12.0, segments=32, sides=16):
    verts, faces = [], []
    for i in range(segments + 1):
        a = 2 * math.pi * i / segments
        for j in range(sides + 1):
            b = 2 * math.pi * j / sides
            n = (math.cos(b) * math.cos(a), math.cos(b) * math.sin(a), math.sin(b))
            p = ((major + minor * math.cos(b)) * math.cos(a), (major + minor * math.cos(b)) * math.sin(a), minor * math.sin(b))
            verts.append((p, n, (i / segments, j / sides)))
    row = sides + 1
    for i in range(segments):
        for j in range(sides):
            a, b, c, d = i * row + j, (i + 1) * row + j, (i + 1) * row + j + 1, i * row + j + 1
            faces += [(a, b, c), (a, c, d)]
    check_ccw(verts, faces)
    return verts, faces


def write_models():
    out = os.path.join(GAME, "models", "parallax9")
    write_text(os.path.join(out, "sphere.obj"), obj_text("sphere", "UV sphere, radius 40, 32 x 16 segments, resting on z = 0",
                                                          "parallax9/prop_sphere", *sphere_model()))
    write_text(os.path.join(out, "box.obj"), obj_text("box", "64-unit cube, its bottom face on z = 0", "parallax9/prop_box",
                                                      *box_model()))
    write_text(os.path.join(out, "torus.obj"), obj_text("torus", "torus about Z, radii 32 and 12, centred on the origin",
                                                        "parallax9/prop_torus", *torus_model()))
    write_text(os.path.join(out, "sphere_striped.obj"), obj_text("sphere_striped", "the sphere with the striped-mask material",
                                                                  "parallax9/prop_striped", *sphere_model()))
    mtl = ["# parallax9.mtl: names only; the engine reads materials/NAME.vmt for `usemtl NAME`.",
           "# Generated by %s." % GENERATOR]
    for name in ("parallax9/prop_sphere", "parallax9/prop_box", "parallax9/prop_torus", "parallax9/prop_striped"):
        mtl += ["newmtl %s" % name, "Kd 1 1 1"]
    write_text(os.path.join(out, "parallax9.mtl"), "\n".join(mtl) + "\n")


# --------------------------------------------------------------------------------------------

def main(argv):
    only_maps = "--maps" in argv
    counts = "--counts" in argv
    for scene in SCENES:
        m, expected = scene()
        if counts:
            e, s, sd = m.counts()
            print("%s: %d entities, %d solids, %d sides; %s" % (m.name, e, s, sd, ", ".join("%s: %s" % x for x in expected)))
            continue
        m.write(os.path.join(HERE, m.name + ".vmf"))
    if counts or only_maps:
        return 0
    write_materials()
    write_models()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

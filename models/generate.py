#!/usr/bin/env python3
"""Generate every mesh in models/ and every URDF in urdf/ for zumotwin.

    python3 models/generate.py          (from the repository root, or from anywhere)

Writes, bit-identically on every run:
  models/*.obj       Wavefront OBJ meshes (metres, z up), each with `vn` normals; the TV screen also has `vt`.
  urdf/*.urdf        the Zumo 32U4 robot, three Lego puck variants and the LG 75UK6190 arena.
  models/README.md   the mesh table and the mass table (generated so it never drifts from the files).

Python 3 standard library only. Every dimension is a named constant below with its unit and its source
in docs/hardware.md ("docs/hardware.md §N", confidence H/M/L/EST as defined there).

Mass properties (mass, COM, inertia about the COM) are computed here from simple solids (boxes,
cylinders, polygon prisms; hollow parts as a solid minus a solid) combined with the parallel-axis
theorem, and written into each link's <inertial>. The C++ loader only combines those <inertial> values
(src/description/urdf_loader.hpp); it never recomputes them from shapes.
"""
import math
import os
import sys

# =====================================================================================================
# Dimensions and sources
# =====================================================================================================

# ---- Zumo 32U4 chassis (robot frame: x forward, y left, z up, origin on the floor under the centre) --
CHASSIS_LENGTH = 0.086        # m, x; docs/hardware.md §1 length without blade ≈ 86 mm (48 axle + 38 sprocket) (M)
CHASSIS_BODY_WIDTH = 0.072    # m, y; the tub between the tracks: 85 mm gauge − 13 mm track, §2 (M, geometry)
CHASSIS_BODY_HEIGHT = 0.030   # m, z; docs/hardware.md §15 chassis box height 0.030 m (L/EST)
CHASSIS_CLEARANCE = 0.005     # m, underside above the floor; docs/hardware.md §15 (L: Pet-Mk-IV uses 6 mm)
MAIN_BOARD_THICKNESS = 0.0016  # m, standard FR-4 PCB thickness (EST)
COMPONENT_BLOCK_X = 0.060     # m, board components/LCD/standoffs block on the main board (EST, visual only)
COMPONENT_BLOCK_Y = 0.050     # m, same (EST)
COMPONENT_TOP_Z = 0.040       # m, top of the board stack; docs/hardware.md §1 height incl. main board 38–40 mm (L)
CHASSIS_MASS = 0.25           # kg; docs/hardware.md §1: ≈160 g bare + 4 NiMH ≈104–120 g, less the belts (EST)
CHASSIS_COM_Z = 0.015         # m; docs/hardware.md §1 COM of the bare Zumo ≈ 12–15 mm, cells low in the tub (EST)

# ---- Tracks and sprockets (docs/hardware.md §2, §15) ----
TRACK_GAUGE = 0.085           # m, track centre-to-centre; docs/hardware.md §2 gauge 85 mm (M)
TRACK_WIDTH = 0.013           # m, belt width (y); docs/hardware.md §2 ≈ 12–13 mm = 98 − 85 (L)
SPROCKET_DIAMETER = 0.0375    # m, track outer Ø over the sprocket; docs/hardware.md §2 38–39, §3/§4 use 37.5 (M)
AXLE_SPACING = 0.048          # m, sprocket axle spacing; docs/hardware.md §2 ≈ 48 mm (M)
BELT_THICKNESS = 0.0025       # m, silicone belt incl. teeth (EST, visual only)
SPROCKET_WIDTH = 0.010        # m, sprocket disc width inside the belt (EST, visual only)
SPROCKET_GAP = 0.0005         # m, radial gap sprocket–belt so the two surfaces never coincide (visual only)
TRACK_MASS = 0.005            # kg per belt (EST: ≈ 86 × 13 × 2.5 mm of silicone ≈ 4–5 g)
CONTACT_SPHERE_RADIUS = 0.004  # m; docs/hardware.md §15 Bullet contacts: 3 spheres r 0.004 per track
CONTACT_SPHERE_X = (-0.024, 0.0, 0.024)  # m; docs/hardware.md §15, under the two axles and midway

# ---- Skirt, wedge and acrylic plate (docs/hardware.md §14, §15) ----
SKIRT_RADIUS = 0.069          # m, circle radius r; docs/hardware.md §14 (L: 40 px × 1.72 mm/px), §15
WEDGE_APEX_X = 0.119          # m, apex distance L ahead of the centre; docs/hardware.md §14 (L), §15
SKIRT_BAND_THICKNESS = 0.005  # m, foam board; docs/hardware.md §14 ≈ 5 mm (EST), §15
SKIRT_BOTTOM_Z = 0.002        # m, floor clearance; docs/hardware.md §15 (EST; must stay below the puck height)
SKIRT_TOP_Z = 0.027           # m, = bottom + 0.025 band height; docs/hardware.md §15 (EST)
SKIRT_ARC_SEGMENTS = 64       # segments on the circular arc (≥ 48 points requested; 65 points + apex)
FOAM_AREAL_DENSITY = 0.3      # kg/m², 5 mm foam board; docs/hardware.md §14 (EST)
ACRYLIC_DENSITY = 1190.0      # kg/m³, PMMA (handbook value); only used to report the implied cut-outs
PLATE_BOTTOM_Z = COMPONENT_TOP_Z  # m, the acrylic plate rests on the main-board stack
PLATE_THICKNESS = 0.003       # m; docs/hardware.md §1 "2–3 mm acrylic" (EST)
SKIRT_MASS = 0.05             # kg, plate + band; docs/hardware.md §1 plate + skirt + mount ≈ 30–70 g (EST)

# ---- Pixy mount post and robot marker ----
MOUNT_SIDE = 0.012            # m, square post cross-section (EST)
MOUNT_BOTTOM_Z = PLATE_BOTTOM_Z + PLATE_THICKNESS  # m, stands on the plate (0.043)
MOUNT_TOP_Z = 0.105           # m, top of the post, inside the Pixy body (EST, carries the camera 0.12 m high)
MOUNT_MASS = 0.005            # kg (EST)
MARKER_RADIUS = 0.025         # m, colour collar round the camera post (EST; big enough to be ≥ 20 px blocks)
MARKER_HEIGHT = 0.035         # m (EST)
MARKER_CENTRE_Z = 0.065       # m, collar spans 0.0475–0.0825, above the plate, below the Pixy (EST)
MARKER_MASS = 0.005           # kg (EST)

# ---- Pixy CMUcam5 (docs/hardware.md §8, §15) ----
PIXY_WIDTH = 0.053            # m, y; docs/hardware.md §8 size 53 × 51 × 36 mm (M)
PIXY_HEIGHT = 0.051           # m, z; same
PIXY_DEPTH = 0.036            # m, x, board stack + lens; same
LENS_DIAMETER = 0.014         # m, M12 lens barrel (EST)
LENS_LENGTH = 0.012           # m, lens protrusion in front of the board stack (EST)
PIXY_BODY_DEPTH = PIXY_DEPTH - LENS_LENGTH  # m, 0.024: board stack, centred on the pixy link origin
# m, body centre on the centre line (docs/hardware.md §8, §15: EST 80-120 mm high, 20-40 deg down). 0.12 m
# high and 0.05 m ahead so that the lens sees the top of a puck touching the wedge apex over the
# 27 mm skirt wall: OC2's puck rule steers by the puck it is pushing. From (0.01, 0, 0.10) the wall
# hid that puck and the robots swept pucks outwards (docs/oc2-diagnosis.md §3).
PIXY_POSITION = (0.050, 0.0, 0.120)
PIXY_PITCH = math.radians(30.0)      # rad, tilt down; docs/hardware.md §15 30° down (EST)
PIXY_MASS = 0.027             # kg; docs/hardware.md §8 27 g (M)
PIXY_LENS_MASS = 0.003        # kg, share of the 27 g in the lens (EST)

# ---- Sensor frames (docs/hardware.md §5, §15) ----
PROXIMITY_FRONT_POSITION = (0.043, 0.0, 0.020)  # m, chassis front face, mid height (EST; §6 front IR)
LINE_SENSOR_X = 0.045         # m; docs/hardware.md §5 x ≈ +45 for all (L), §15
LINE_SENSOR_Z = 0.0035        # m; docs/hardware.md §5 3–4 mm above the floor (L), §15 0.0035
LINE_SENSOR_Y = (0.045, 0.010, 0.0, -0.010, -0.045)  # m, DN1 … DN5; docs/hardware.md §5 (L), §15

# ---- Lego pucks (docs/hardware.md §13) ----
STUD_PITCH = 0.008            # m; docs/hardware.md §13 (H)
PART_SHORTFALL = 0.0002       # m, parts are 0.2 mm short of n × pitch; docs/hardware.md §13 (H)
BRICK_HEIGHT = 0.0096         # m, without studs; docs/hardware.md §13 (H)
PLATE_HEIGHT = 0.0032         # m, without studs; docs/hardware.md §13 (H)
STUD_DIAMETER = 0.0048        # m; docs/hardware.md §13 4.8–5.0 (H)
STUD_HEIGHT = 0.0017          # m; docs/hardware.md §13 +1.7–1.8 (H)
LEGO_WALL = 0.0012            # m, side wall; docs/hardware.md §13 wall 1.2 mm (M)
LEGO_TOP = 0.0010             # m, top thickness (EST; common Lego dimension drawings)
TUBE_OD = 0.00651             # m, underside tube outer Ø (EST; common Lego dimension drawings)
TUBE_ID = 0.0048              # m, underside tube inner Ø (EST; same)
ABS_DENSITY = 1050.0          # kg/m³; docs/hardware.md §13 ABS 1.04–1.06 g/cm³ (M)
STUD_SEGMENTS = 16            # facets per stud (visual)

# ---- LG 75UK6190 arena (arena frame: origin at the screen's bottom-left corner, screen at z = 0) ----
SCREEN_W = 1.649              # m, active area along x; docs/hardware.md §11 (M geometry, L 74.5")
SCREEN_H = 0.928              # m, active area along y; docs/hardware.md §11
SCREEN_COLLISION_DEPTH = 0.02  # m, collision slab under the screen surface (thick enough for Bullet)
BEZEL = 0.01                  # m, TV body beyond the active area on each side (EST)
PANEL_DEPTH = 0.06            # m, TV body thickness below the screen (EST)
WALL_THICKNESS = 0.02         # m (EST)
WALL_HEIGHT = 0.03            # m; docs/hardware.md §15 walls 0.03 m high (EST)

# ---- Colours (linear RGBA 0..1; one material per visual) ----
MATERIALS = {
    "zumo_black": (0.10, 0.10, 0.11, 1.0),      # Zumo chassis tub and main board
    "track_silicone": (0.03, 0.03, 0.03, 1.0),  # black silicone belts
    "skirt_foam": (0.95, 0.95, 0.92, 1.0),      # white foam board
    "acrylic_clear": (0.75, 0.80, 0.85, 0.30),  # clear acrylic plate: see-through (alpha < 1)
    "mount_grey": (0.55, 0.55, 0.57, 1.0),      # camera post
    "pixy_dark": (0.12, 0.12, 0.14, 1.0),       # Pixy board and lens
    # Marker seen by other robots' Pixys: saturated green, the colour farthest from both the red pucks
    # and the grey screen in the Pixy chroma u = (R−G)/(R+G+B), v = (B−G)/(R+G+B) (docs/hardware.md §9);
    # see marker_chroma_note().
    "robot_marker": (0.10, 0.80, 0.10, 1.0),
    "puck_red": (0.80, 0.05, 0.05, 1.0),        # red Lego; docs/hardware.md §13 (H: red)
    "tv_screen": (0.0, 0.0, 0.0, 1.0),          # black; the renderer maps the field image onto it
    "tv_panel": (0.15, 0.15, 0.16, 1.0),        # TV body
    "arena_wall": (0.80, 0.80, 0.80, 1.0),      # light-grey walls
}

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
MODELS_DIR = os.path.join(REPO, "models")
URDF_DIR = os.path.join(REPO, "urdf")
MESH_REF = "../models/"       # mesh paths as written in the URDFs, relative to the URDF file


# =====================================================================================================
# Small linear algebra (3-vectors as tuples, 3 × 3 matrices as tuples of rows)
# =====================================================================================================

def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def scale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normalized(a):
    n = math.sqrt(dot(a, a))
    return scale(a, 1.0 / n)


def mat_vec(m, v):
    return tuple(dot(row, v) for row in m)


def mat_mul(a, b):
    return tuple(tuple(sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)) for i in range(3))


def transpose(m):
    return tuple(tuple(m[j][i] for j in range(3)) for i in range(3))


def mat_add(a, b):
    return tuple(tuple(a[i][j] + b[i][j] for j in range(3)) for i in range(3))


def mat_scale(m, s):
    return tuple(tuple(m[i][j] * s for j in range(3)) for i in range(3))


IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def rpy_matrix(rpy):
    """URDF convention: R = Rz(yaw) · Ry(pitch) · Rx(roll), fixed axes."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = ((1, 0, 0), (0, cr, -sr), (0, sr, cr))
    ry = ((cp, 0, sp), (0, 1, 0), (-sp, 0, cp))
    rz = ((cy, -sy, 0), (sy, cy, 0), (0, 0, 1))
    return mat_mul(rz, mat_mul(ry, rx))


# =====================================================================================================
# Mass properties of simple solids
# =====================================================================================================

class MassProps:
    """Mass (kg), centre of mass (m) and inertia tensor about the COM (kg m²), all in one frame.

    A negative mass is allowed: it subtracts a solid (a cavity) when combined."""

    def __init__(self, mass, com, inertia):
        self.mass = mass
        self.com = com
        self.inertia = inertia

    def scaled_to(self, mass):
        """Same shape and COM, total mass `mass` (density rescaled)."""
        f = mass / self.mass
        return MassProps(mass, self.com, mat_scale(self.inertia, f))

    def transformed(self, rotation, translation):
        """Express in a parent frame: com' = R c + t, I' = R I Rᵀ."""
        return MassProps(self.mass, add(mat_vec(rotation, self.com), translation),
                         mat_mul(rotation, mat_mul(self.inertia, transpose(rotation))))


def parallel_axis(mass, d):
    """Inertia of a point mass at offset d: m (|d|² E − d dᵀ)."""
    dd = dot(d, d)
    return tuple(tuple(mass * ((dd if i == j else 0.0) - d[i] * d[j]) for j in range(3)) for i in range(3))


def combine(parts):
    """Rigid union of solids (negative masses subtract) via the parallel-axis theorem."""
    mass = sum(p.mass for p in parts)
    com = scale(tuple(sum(p.mass * p.com[i] for p in parts) for i in range(3)), 1.0 / mass)
    inertia = ((0.0,) * 3,) * 3
    for p in parts:
        inertia = mat_add(inertia, mat_add(p.inertia, parallel_axis(p.mass, sub(p.com, com))))
    return MassProps(mass, com, inertia)


def solid_box(size, centre, density=1.0):
    """Axis-aligned box, full extents `size`."""
    a, b, c = size
    m = density * a * b * c
    inertia = ((m * (b * b + c * c) / 12, 0.0, 0.0),
               (0.0, m * (a * a + c * c) / 12, 0.0),
               (0.0, 0.0, m * (a * a + b * b) / 12))
    return MassProps(m, centre, inertia)


def solid_cylinder(radius, length, centre, axis=2, density=1.0):
    """Cylinder along coordinate axis `axis` (0 x, 1 y, 2 z), centred at `centre`."""
    m = density * math.pi * radius * radius * length
    i_axial = m * radius * radius / 2
    i_radial = m * (3 * radius * radius + length * length) / 12
    diag = [i_radial] * 3
    diag[axis] = i_axial
    return MassProps(m, centre, tuple(tuple(diag[i] if i == j else 0.0 for j in range(3)) for i in range(3)))


def solid_tube(outer_radius, inner_radius, length, centre, axis=2, density=1.0):
    """Thick-walled tube: outer cylinder minus the bore."""
    outer = solid_cylinder(outer_radius, length, centre, axis, density)
    bore = solid_cylinder(inner_radius, length, centre, axis, density)
    return combine([outer, MassProps(-bore.mass, bore.com, mat_scale(bore.inertia, -1.0))])


def cavity(props):
    """The same solid with negative mass, to subtract it in combine()."""
    return MassProps(-props.mass, props.com, mat_scale(props.inertia, -1.0))


def polygon_moments(poly):
    """Area integrals of a simple CCW polygon about the origin: A, ∫x, ∫y, ∫x², ∫y², ∫xy (dA)."""
    a = sx = sy = sxx = syy = sxy = 0.0
    for i in range(len(poly)):
        x0, y0 = poly[i]
        x1, y1 = poly[(i + 1) % len(poly)]
        c = x0 * y1 - x1 * y0
        a += c / 2
        sx += (x0 + x1) * c / 6
        sy += (y0 + y1) * c / 6
        sxx += (x0 * x0 + x0 * x1 + x1 * x1) * c / 12
        syy += (y0 * y0 + y0 * y1 + y1 * y1) * c / 12
        sxy += (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * c / 24
    return a, sx, sy, sxx, syy, sxy


def solid_prism(poly, z0, z1, density=1.0):
    """Right prism: CCW polygon `poly` in the xy plane extruded from z0 to z1."""
    a, sx, sy, sxx, syy, sxy = polygon_moments(poly)
    h = z1 - z0
    m = density * a * h
    # Second moments S = ∫ r rᵀ dm about the origin.
    s_zz = density * a * (z1 ** 3 - z0 ** 3) / 3
    s_xz = density * sx * (z1 ** 2 - z0 ** 2) / 2
    s_yz = density * sy * (z1 ** 2 - z0 ** 2) / 2
    s = ((density * h * sxx, density * h * sxy, s_xz),
         (density * h * sxy, density * h * syy, s_yz),
         (s_xz, s_yz, s_zz))
    trace = s[0][0] + s[1][1] + s[2][2]
    i_origin = tuple(tuple((trace if i == j else 0.0) - s[i][j] for j in range(3)) for i in range(3))
    com = (sx / a, sy / a, (z0 + z1) / 2)
    i_com = mat_add(i_origin, mat_scale(parallel_axis(m, com), -1.0))
    return MassProps(m, com, i_com)


def self_test_mass_props():
    """Cross-check the prism formula against the box formula, and a subtraction against a tube."""
    box = solid_box((0.3, 0.2, 0.1), (0.15, 0.1, 0.35))
    prism = solid_prism([(0, 0), (0.3, 0), (0.3, 0.2), (0, 0.2)], 0.3, 0.4)
    assert abs(box.mass - prism.mass) < 1e-12
    for i in range(3):
        assert abs(box.com[i] - prism.com[i]) < 1e-12
        for j in range(3):
            assert abs(box.inertia[i][j] - prism.inertia[i][j]) < 1e-12, (i, j)
    tube = solid_tube(2.0, 1.0, 1.0, (0, 0, 0))
    assert abs(tube.inertia[2][2] - tube.mass * (4.0 + 1.0) / 2) < 1e-9


# =====================================================================================================
# Triangle meshes and OBJ output
# =====================================================================================================

class Mesh:
    """Triangles with per-corner position, unit normal and optional texture coordinate."""

    def __init__(self):
        self.triangles = []   # [((p, n, uv), (p, n, uv), (p, n, uv))], CCW seen from the normal side

    def tri(self, a, b, c):
        self.triangles.append((a, b, c))

    def quad(self, a, b, c, d):
        """Quad a-b-c-d, CCW seen from outside, split along a-c."""
        self.tri(a, b, c)
        self.tri(a, c, d)

    def flat_quad(self, p0, p1, p2, p3):
        n = normalized(cross(sub(p1, p0), sub(p2, p0)))
        self.quad((p0, n, None), (p1, n, None), (p2, n, None), (p3, n, None))


def add_box(mesh, lo, hi, skip=()):
    """Axis-aligned box between corners lo and hi; `skip` lists hidden faces like '-z' or '+x'."""
    for a in range(3):
        b, c = (a + 1) % 3, (a + 2) % 3   # e_b × e_c = e_a, so this corner order is CCW seen from +a
        for sign, coord in (("+", hi[a]), ("-", lo[a])):
            if sign + "xyz"[a] in skip:
                continue
            corners = []
            for ub, uc in ((lo[b], lo[c]), (hi[b], lo[c]), (hi[b], hi[c]), (lo[b], hi[c])):
                p = [0.0, 0.0, 0.0]
                p[a], p[b], p[c] = coord, ub, uc
                corners.append(tuple(p))
            if sign == "-":
                corners.reverse()
            mesh.flat_quad(*corners)


# Right-handed (axis, e1, e2) frames with e1 × e2 = axis, for cylinders along x, y or z.
CYLINDER_FRAMES = {
    "x": ((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    "y": ((0, 1, 0), (0, 0, 1), (1, 0, 0)),
    "z": ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
}


def add_cylinder(mesh, base, axis, radius, length, segments, bottom_cap=True, top_cap=True):
    """Cylinder from `base` (centre of the bottom cap) along +axis; smooth side normals, flat caps."""
    a, e1, e2 = CYLINDER_FRAMES[axis]
    top = add(base, scale(a, length))
    ring = []
    for k in range(segments):
        t = 2 * math.pi * k / segments
        ring.append(add(scale(e1, math.cos(t)), scale(e2, math.sin(t))))  # unit radial direction
    for k in range(segments):
        n0, n1 = ring[k], ring[(k + 1) % segments]
        b0, b1 = add(base, scale(n0, radius)), add(base, scale(n1, radius))
        t0, t1 = add(top, scale(n0, radius)), add(top, scale(n1, radius))
        mesh.quad((b0, n0, None), (b1, n1, None), (t1, n1, None), (t0, n0, None))
        if top_cap:
            mesh.tri((top, a, None), (t0, a, None), (t1, a, None))
        if bottom_cap:
            down = scale(a, -1.0)
            mesh.tri((base, down, None), (b1, down, None), (b0, down, None))


class Outline:
    """Closed CCW 2D outline. normals[i] is a smooth (unit) outward normal at vertex i, or None where
    the outline has a corner; edges use the vertex normals when given, else their own flat normal."""

    def __init__(self, points, normals):
        self.points = points
        self.normals = normals

    def scaled(self, s):
        return Outline([(x * s, y * s) for x, y in self.points], self.normals)

    def edge_normals(self, i):
        """Outward normals at the two ends of edge i → i+1."""
        j = (i + 1) % len(self.points)
        (x0, y0), (x1, y1) = self.points[i], self.points[j]
        length = math.hypot(x1 - x0, y1 - y0)
        flat = ((y1 - y0) / length, -(x1 - x0) / length)   # right of travel = outside for a CCW loop
        return (self.normals[i] or flat), (self.normals[j] or flat)


def place(frame, u, v, w):
    """Map outline-plane coordinates (u, v) and extrusion coordinate w to 3D with rotation `frame`."""
    return mat_vec(frame, (u, v, w))


def add_outline_wall(mesh, outline, w0, w1, frame=IDENTITY, inward=False):
    """Side wall of `outline` extruded from w0 to w1; normals outward (or inward for a bore)."""
    n = len(outline.points)
    for i in range(n):
        j = (i + 1) % n
        (ui, vi), (uj, vj) = outline.points[i], outline.points[j]
        ni, nj = outline.edge_normals(i)
        sgn = -1.0 if inward else 1.0
        ni3 = mat_vec(frame, (sgn * ni[0], sgn * ni[1], 0.0))
        nj3 = mat_vec(frame, (sgn * nj[0], sgn * nj[1], 0.0))
        a = (place(frame, ui, vi, w0), ni3, None)
        b = (place(frame, uj, vj, w0), nj3, None)
        c = (place(frame, uj, vj, w1), nj3, None)
        d = (place(frame, ui, vi, w1), ni3, None)
        if inward:
            mesh.quad(a, d, c, b)
        else:
            mesh.quad(a, b, c, d)


def add_outline_cap(mesh, outline, w, up, frame=IDENTITY):
    """Filled convex outline at w (fan from vertex 0), facing +w if `up` else −w."""
    normal = mat_vec(frame, (0.0, 0.0, 1.0 if up else -1.0))
    pts = [place(frame, u, v, w) for u, v in outline.points]
    for k in range(1, len(pts) - 1):
        tri = [(pts[0], normal, None), (pts[k], normal, None), (pts[k + 1], normal, None)]
        if not up:
            tri.reverse()
        mesh.tri(*tri)


def add_outline_ring(mesh, outer, inner, w, up, frame=IDENTITY):
    """Flat ring between two outlines with the same vertex count (inner[i] faces outer[i])."""
    normal = mat_vec(frame, (0.0, 0.0, 1.0 if up else -1.0))
    n = len(outer.points)
    for i in range(n):
        j = (i + 1) % n
        quad = [(place(frame, *outer.points[i], w), normal, None),
                (place(frame, *outer.points[j], w), normal, None),
                (place(frame, *inner.points[j], w), normal, None),
                (place(frame, *inner.points[i], w), normal, None)]
        if not up:
            quad.reverse()
        mesh.quad(*quad)


def check_mesh(name, mesh, closed):
    """Reject wrong winding (geometric normal against the stored normals), non-unit normals,
    degenerate triangles, and, for meshes that must be watertight, open or non-manifold edges."""
    for a, b, c in mesh.triangles:
        g = cross(sub(b[0], a[0]), sub(c[0], a[0]))
        area2 = math.sqrt(dot(g, g))
        assert area2 > 1e-14, "%s: degenerate triangle %r" % (name, (a[0], b[0], c[0]))
        mean_n = add(add(a[1], b[1]), c[1])
        assert dot(g, mean_n) > 0, "%s: triangle wound against its normals %r" % (name, (a[0], b[0], c[0]))
        for corner in (a, b, c):
            assert abs(dot(corner[1], corner[1]) - 1.0) < 1e-9, "%s: non-unit normal" % name
    if closed:
        edges = {}
        for tri in mesh.triangles:
            keys = [fmt_vec(corner[0]) for corner in tri]
            for k in range(3):
                e = (keys[k], keys[(k + 1) % 3])
                edges[e] = edges.get(e, 0) + 1
        for (p, q), count in edges.items():
            assert count == 1 and edges.get((q, p)) == 1, "%s: not watertight at %s-%s" % (name, p, q)


def mesh_volume(mesh):
    """Enclosed volume of a closed mesh (divergence theorem)."""
    return sum(dot(a[0], cross(b[0], c[0])) for a, b, c in mesh.triangles) / 6.0


def fmt_num(x):
    """Fixed 1 µm (or 1e-6) resolution; never '-0.000000'."""
    s = "%.6f" % x
    return "0.000000" if s == "-0.000000" else s


def fmt_vec(v):
    return " ".join(fmt_num(c) for c in v)


# OBJ and URDF files are kept pure ASCII (any parser copes); the README may use Unicode.
ASCII_SUBSTITUTES = {"×": "x", "Ø": "dia ", "±": "+/-", "§": "sec. ", "°": " deg", "…": "...", "−": "-",
                     "–": "-", "—": "-", "²": "^2", "³": "^3", "≈": "~", "≥": ">=", "≤": "<="}


def ascii_text(text):
    for u, a in ASCII_SUBSTITUTES.items():
        text = text.replace(u, a)
    text.encode("ascii")   # raises if a character has no substitute
    return text


def obj_text(mesh, header):
    """OBJ text: comment header, then deduplicated v / vt / vn and triangle faces. One object, no
    groups or materials, so assimp returns a single mesh (the URDF supplies the colour)."""
    has_uv = mesh.triangles[0][0][2] is not None
    tables = {"v": {}, "vt": {}, "vn": {}}
    order = {"v": [], "vt": [], "vn": []}

    def index(kind, text):
        table = tables[kind]
        if text not in table:
            table[text] = len(table) + 1
            order[kind].append(text)
        return table[text]

    faces = []
    for tri in mesh.triangles:
        refs = []
        for p, n, uv in tri:
            assert (uv is not None) == has_uv, "mixed texcoords"
            vi = index("v", fmt_vec(p))
            ni = index("vn", fmt_vec(normalized(n)))
            if has_uv:
                refs.append("%d/%d/%d" % (vi, index("vt", fmt_vec(uv[:2])), ni))
            else:
                refs.append("%d//%d" % (vi, ni))
        faces.append("f " + " ".join(refs))
    lines = ["# " + ascii_text(h) if h else "#" for h in header]
    lines.append("# %d vertices, %d triangles" % (len(order["v"]), len(mesh.triangles)))
    for kind in ("v", "vt", "vn"):
        lines.extend(kind + " " + text for text in order[kind])
    lines.extend(faces)
    return "\n".join(lines) + "\n"


# =====================================================================================================
# Zumo 32U4 geometry
# =====================================================================================================

def skirt_outline():
    """Circle r about the origin plus the tangent triangle with apex at (L, 0) (docs/hardware.md §14,
    BOTSlab/cwaggle CPlowBody). CCW from the apex; arc points carry radial normals, the apex is a corner.
    At the tangent points the radial normal equals the straight side's normal, so shading is smooth there."""
    r, big_l = SKIRT_RADIUS, WEDGE_APEX_X
    half_angle = math.acos(r / big_l)          # polar angle of the tangent points
    points, normals = [(big_l, 0.0)], [None]
    for k in range(SKIRT_ARC_SEGMENTS + 1):
        t = half_angle + (2 * math.pi - 2 * half_angle) * k / SKIRT_ARC_SEGMENTS
        points.append((r * math.cos(t), r * math.sin(t)))
        normals.append((math.cos(t), math.sin(t)))
    outline = Outline(points, normals)
    # The tangent points the brief quotes: x = r²/L, y = ±r·√(L² − r²)/L.
    xt, yt = r * r / big_l, r * math.sqrt(big_l ** 2 - r ** 2) / big_l
    assert abs(points[1][0] - xt) < 1e-12 and abs(points[1][1] - yt) < 1e-12
    assert polygon_moments(points)[0] > 0, "outline must be CCW"
    return outline


def skirt_inner_outline():
    """Inner face of the foam band. Offsetting the circle-plus-tangent-triangle inward by t gives the
    same shape scaled by (r − t)/r (circle r − t, sides still tangent, apex at L·(r − t)/r), so the
    inner outline is the outer one scaled, vertex for vertex."""
    return skirt_outline().scaled((SKIRT_RADIUS - SKIRT_BAND_THICKNESS) / SKIRT_RADIUS)


def zumo_chassis_mesh():
    mesh = Mesh()
    hx, hy = CHASSIS_LENGTH / 2, CHASSIS_BODY_WIDTH / 2
    body_top = CHASSIS_CLEARANCE + CHASSIS_BODY_HEIGHT
    board_top = body_top + MAIN_BOARD_THICKNESS
    add_box(mesh, (-hx, -hy, CHASSIS_CLEARANCE), (hx, hy, body_top), skip=("+z",))  # top under the board
    add_box(mesh, (-hx, -hy, body_top), (hx, hy, board_top))
    cx, cy = COMPONENT_BLOCK_X / 2, COMPONENT_BLOCK_Y / 2
    add_box(mesh, (-cx, -cy, board_top), (cx, cy, COMPONENT_TOP_Z), skip=("-z",))
    return mesh


def track_profile(radius):
    """Stadium in the (x, z) plane: two half circles at x = ±axle/2, centre height = outer sprocket
    radius (bottom of the outer belt at z = 0). All vertices smooth: the stadium is C¹."""
    zc = SPROCKET_DIAMETER / 2
    half = 16                                   # segments per half circle
    points, normals = [], []
    for cx, start in ((AXLE_SPACING / 2, -math.pi / 2), (-AXLE_SPACING / 2, math.pi / 2)):
        for k in range(half + 1):
            t = start + math.pi * k / half
            points.append((cx + radius * math.cos(t), zc + radius * math.sin(t)))
            normals.append((math.cos(t), math.sin(t)))
    return Outline(points, normals)


# Track frame: profile coordinates (u, v) = (x, z), extrusion w along −y (a proper rotation, det +1).
TRACK_PROFILE_FRAME = ((1.0, 0.0, 0.0), (0.0, 0.0, -1.0), (0.0, 1.0, 0.0))


def zumo_track_mesh():
    mesh = Mesh()
    outer_r = SPROCKET_DIAMETER / 2
    outer, inner = track_profile(outer_r), track_profile(outer_r - BELT_THICKNESS)
    w = TRACK_WIDTH / 2
    f = TRACK_PROFILE_FRAME
    add_outline_wall(mesh, outer, -w, w, f)
    add_outline_wall(mesh, inner, -w, w, f, inward=True)
    add_outline_ring(mesh, outer, inner, w, True, f)     # the w = +w side (y = −w/2 after the frame)
    add_outline_ring(mesh, outer, inner, -w, False, f)
    sprocket_r = outer_r - BELT_THICKNESS - SPROCKET_GAP
    for x in (-AXLE_SPACING / 2, AXLE_SPACING / 2):
        add_cylinder(mesh, (x, -SPROCKET_WIDTH / 2, outer_r), "y", sprocket_r, SPROCKET_WIDTH, 32)
    return mesh


def zumo_skirt_band_mesh():
    mesh = Mesh()
    outer, inner = skirt_outline(), skirt_inner_outline()
    add_outline_wall(mesh, outer, SKIRT_BOTTOM_Z, SKIRT_TOP_Z)
    add_outline_wall(mesh, inner, SKIRT_BOTTOM_Z, SKIRT_TOP_Z, inward=True)
    add_outline_ring(mesh, outer, inner, SKIRT_TOP_Z, True)
    add_outline_ring(mesh, outer, inner, SKIRT_BOTTOM_Z, False)
    return mesh


def zumo_plate_mesh():
    mesh = Mesh()
    outline = skirt_outline()
    top = PLATE_BOTTOM_Z + PLATE_THICKNESS
    add_outline_wall(mesh, outline, PLATE_BOTTOM_Z, top)
    add_outline_cap(mesh, outline, top, True)
    add_outline_cap(mesh, outline, PLATE_BOTTOM_Z, False)
    return mesh


def zumo_wedge_collision_mesh():
    """Triangular prism of the wedge: apex (L, 0) and the two tangent points, z from the skirt bottom to
    its top. Together with the skirt's collision cylinder (radius r) it is exactly the skirt outline:
    circle plus tangent triangle. Six vertices keep GJK/EPA exact and cheap, where a 132-point prism
    of the whole outline (many coplanar points) let pucks be found millimetres deep in the skirt."""
    mesh = Mesh()
    r, big_l = SKIRT_RADIUS, WEDGE_APEX_X
    xt, yt = r * r / big_l, r * math.sqrt(big_l ** 2 - r ** 2) / big_l
    flat = Outline([(big_l, 0.0), (xt, yt), (xt, -yt)], [None] * 3)
    add_outline_wall(mesh, flat, SKIRT_BOTTOM_Z, SKIRT_TOP_Z)
    add_outline_cap(mesh, flat, SKIRT_TOP_Z, True)
    add_outline_cap(mesh, flat, SKIRT_BOTTOM_Z, False)
    return mesh


def pixy_mesh():
    """In the pixy link frame: x = viewing direction, board stack centred on the origin."""
    mesh = Mesh()
    hd, hw, hh = PIXY_BODY_DEPTH / 2, PIXY_WIDTH / 2, PIXY_HEIGHT / 2
    add_box(mesh, (-hd, -hw, -hh), (hd, hw, hh))
    add_cylinder(mesh, (hd, 0.0, 0.0), "x", LENS_DIAMETER / 2, LENS_LENGTH, 24, bottom_cap=False)
    return mesh


# =====================================================================================================
# Lego geometry and mass
# =====================================================================================================

class LegoPart:
    def __init__(self, name, title, studs, height, expected_mass):
        self.name = name
        self.title = title
        self.studs = studs                    # studs per side (square parts)
        self.height = height                  # m, body height without studs
        self.expected_mass = expected_mass    # kg, docs/hardware.md §13 / brief figure, checked to ±10 %
        self.side = studs * STUD_PITCH - PART_SHORTFALL

    def stud_centres(self):
        offs = [(k - (self.studs - 1) / 2) * STUD_PITCH for k in range(self.studs)]
        return [(x, y) for x in offs for y in offs]

    def tube_centres(self):
        """Underside tubes sit between stud rows: (n − 1)² of them."""
        offs = [(k - (self.studs - 2) / 2) * STUD_PITCH for k in range(self.studs - 1)]
        return [(x, y) for x in offs for y in offs]


LEGO_PARTS = (
    LegoPart("lego_4x4_brick", "Lego brick 4 × 4 (generic square brick)", 4, BRICK_HEIGHT, 0.0042),
    LegoPart("lego_2x2_brick", "Lego brick 2 × 2 (part 3003)", 2, BRICK_HEIGHT, 0.00115),
    LegoPart("lego_4x4_plate", "Lego plate 4 × 4 (part 3031)", 4, PLATE_HEIGHT, 0.0022),
)


def lego_mesh(part):
    """Closed body box (the open underside rests on the screen and is never seen) plus studs
    (no stud bottom caps: they lie inside the body's top face)."""
    mesh = Mesh()
    h = part.side / 2
    add_box(mesh, (-h, -h, 0.0), (h, h, part.height))
    for x, y in part.stud_centres():
        add_cylinder(mesh, (x, y, part.height), "z", STUD_DIAMETER / 2, STUD_HEIGHT, STUD_SEGMENTS,
                     bottom_cap=False)
    return mesh


def lego_mass_props(part):
    """The real moulded shell, not a solid box: outer box − underside cavity (walls 1.2 mm, top
    1.0 mm) + solid studs + underside tubes (OD 6.51, ID 4.8 mm, cavity height), ABS density."""
    rho = ABS_DENSITY
    s, h = part.side, part.height
    inner = s - 2 * LEGO_WALL
    cavity_h = h - LEGO_TOP
    parts = [solid_box((s, s, h), (0, 0, h / 2), rho),
             cavity(solid_box((inner, inner, cavity_h), (0, 0, cavity_h / 2), rho))]
    for x, y in part.stud_centres():
        parts.append(solid_cylinder(STUD_DIAMETER / 2, STUD_HEIGHT, (x, y, h + STUD_HEIGHT / 2), 2, rho))
    for x, y in part.tube_centres():
        parts.append(solid_tube(TUBE_OD / 2, TUBE_ID / 2, cavity_h, (x, y, cavity_h / 2), 2, rho))
    props = combine(parts)
    assert abs(props.mass / part.expected_mass - 1) < 0.1, (part.name, props.mass)
    return props


# =====================================================================================================
# Arena geometry
# =====================================================================================================

def tv_screen_mesh():
    """One quad at z = 0 over [0, W] × [0, H]; u = x / W, v = y / H (OBJ/OpenGL convention: v = 0 is
    the bottom row of the image), so texcoord (0, 0) is the arena origin and (1, 1) is (W, H)."""
    mesh = Mesh()
    up = (0.0, 0.0, 1.0)
    corners = [(0.0, 0.0), (SCREEN_W, 0.0), (SCREEN_W, SCREEN_H), (0.0, SCREEN_H)]
    verts = [((x, y, 0.0), up, (x / SCREEN_W, y / SCREEN_H)) for x, y in corners]
    mesh.quad(*verts)
    return mesh


def rectangle_outline(x0, y0, x1, y1):
    return Outline([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], [None] * 4)


def tv_panel_mesh():
    """TV body: sides and bottom of the slab under the screen, and a top bezel ring around (not
    under) the active area, so nothing is coplanar with the screen quad (no z-fighting)."""
    mesh = Mesh()
    outer = rectangle_outline(-BEZEL, -BEZEL, SCREEN_W + BEZEL, SCREEN_H + BEZEL)
    inner = rectangle_outline(0.0, 0.0, SCREEN_W, SCREEN_H)
    add_outline_wall(mesh, outer, -PANEL_DEPTH, 0.0)
    add_outline_cap(mesh, outer, -PANEL_DEPTH, False)
    add_outline_ring(mesh, outer, inner, 0.0, True)
    return mesh


def wall_boxes():
    """(name, centre, size). Inner faces on the screen edges; south/north run the full length plus
    both wall thicknesses to close the corners, west/east fit between them."""
    t, h = WALL_THICKNESS, WALL_HEIGHT
    long_len = SCREEN_W + 2 * t
    return [
        ("wall_south", (SCREEN_W / 2, -t / 2, h / 2), (long_len, t, h)),
        ("wall_north", (SCREEN_W / 2, SCREEN_H + t / 2, h / 2), (long_len, t, h)),
        ("wall_west", (-t / 2, SCREEN_H / 2, h / 2), (t, SCREEN_H, h)),
        ("wall_east", (SCREEN_W + t / 2, SCREEN_H / 2, h / 2), (t, SCREEN_H, h)),
    ]


WALL_VISUAL_SEGMENT = 0.25  # m, longest visual box of a wall (see wall_segments)


def wall_segments(size):
    """A wall's visual as abutting boxes at most WALL_VISUAL_SEGMENT long: the camera draws each
    visual at its own level of detail, chosen by its distance from the lens (src/render/lod.hpp),
    so the near end of a wall is refined and its far end is not. Same outline as one box."""
    axis = 0 if size[0] >= size[1] else 1
    n = max(1, math.ceil(size[axis] / WALL_VISUAL_SEGMENT))
    step = size[axis] / n
    visuals = []
    for k in range(n):
        xyz = [0.0, 0.0, 0.0]
        xyz[axis] = -size[axis] / 2 + (k + 0.5) * step
        seg = list(size)
        seg[axis] = step
        visuals.append(Visual(("box", tuple(seg)), "arena_wall", tuple(xyz)))
    return visuals


# =====================================================================================================
# URDF model and writer
# =====================================================================================================

class Visual:
    def __init__(self, geometry, material, xyz=(0, 0, 0), rpy=(0, 0, 0)):
        self.geometry, self.material, self.xyz, self.rpy = geometry, material, xyz, rpy


class Collision:
    def __init__(self, name, geometry, xyz=(0, 0, 0), rpy=(0, 0, 0)):
        self.name, self.geometry, self.xyz, self.rpy = name, geometry, xyz, rpy


class Link:
    def __init__(self, name, comment, visuals=(), collisions=(), inertial=None):
        self.name, self.comment = name, comment
        self.visuals, self.collisions, self.inertial = list(visuals), list(collisions), inertial


class Joint:
    def __init__(self, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0)):
        self.name = "%s_to_%s" % (parent, child)
        self.parent, self.child, self.xyz, self.rpy = parent, child, xyz, rpy


class Robot:
    def __init__(self, name, header, links, joints):
        self.name, self.header, self.links, self.joints = name, header, links, joints


def fmt_urdf(x):
    """Nine significant digits; float noise below 1e-15 written as 0."""
    if abs(x) < 1e-15:
        return "0"
    return "%.9g" % x


def xyz_attr(v):
    return " ".join(fmt_urdf(c) for c in v)


def geometry_xml(g):
    kind = g[0]
    if kind == "mesh":
        return '<mesh filename="%s%s"/>' % (MESH_REF, g[1])
    if kind == "box":
        return '<box size="%s"/>' % xyz_attr(g[1])
    if kind == "cylinder":
        return '<cylinder radius="%s" length="%s"/>' % (fmt_urdf(g[1]), fmt_urdf(g[2]))
    if kind == "sphere":
        return '<sphere radius="%s"/>' % fmt_urdf(g[1])
    raise ValueError(kind)


def origin_xml(xyz, rpy):
    return '<origin xyz="%s" rpy="%s"/>' % (xyz_attr(xyz), xyz_attr(rpy))


def link_xml(link):
    out = ["  <!-- %s -->" % line for line in link.comment]
    if not (link.visuals or link.collisions or link.inertial):
        out.append('  <link name="%s"/>' % link.name)
        return out
    out.append('  <link name="%s">' % link.name)
    for v in link.visuals:
        rgba = MATERIALS[v.material]
        out += ["    <visual>",
                "      " + origin_xml(v.xyz, v.rpy),
                "      <geometry>" + geometry_xml(v.geometry) + "</geometry>",
                '      <material name="%s"><color rgba="%s"/></material>' % (v.material, xyz_attr(rgba)),
                "    </visual>"]
    for c in link.collisions:
        out += ['    <collision name="%s">' % c.name,
                "      " + origin_xml(c.xyz, c.rpy),
                "      <geometry>" + geometry_xml(c.geometry) + "</geometry>",
                "    </collision>"]
    if link.inertial:
        p = link.inertial
        i = p.inertia
        out += ["    <inertial>",
                "      " + origin_xml(p.com, (0, 0, 0)),
                '      <mass value="%s"/>' % fmt_urdf(p.mass),
                '      <inertia ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"/>'
                % tuple(fmt_urdf(x) for x in (i[0][0], i[0][1], i[0][2], i[1][1], i[1][2], i[2][2])),
                "    </inertial>"]
    out.append("  </link>")
    return out


def urdf_text(robot):
    out = ['<?xml version="1.0"?>',
           "<!-- GENERATED by models/generate.py - do not edit; change the generator and re-run it. -->"]
    out += ["<!-- %s -->" % line for line in robot.header]
    out.append('<robot name="%s">' % robot.name)
    for link in robot.links:
        out += link_xml(link)
    out.append("")
    for j in robot.joints:
        out += ['  <joint name="%s" type="fixed">' % j.name,
                '    <parent link="%s"/>' % j.parent,
                '    <child link="%s"/>' % j.child,
                "    " + origin_xml(j.xyz, j.rpy),
                "  </joint>"]
    out.append("</robot>")
    return ascii_text("\n".join(out) + "\n")


def link_poses(robot):
    """Pose (R, t) of every link in the root frame, following the fixed joints."""
    poses = {robot.links[0].name: (IDENTITY, (0.0, 0.0, 0.0))}
    pending = list(robot.joints)
    while pending:
        for j in pending:
            if j.parent in poses:
                r_p, t_p = poses[j.parent]
                r_j = rpy_matrix(j.rpy)
                poses[j.child] = (mat_mul(r_p, r_j), add(t_p, mat_vec(r_p, j.xyz)))
                pending.remove(j)
                break
        else:
            raise ValueError("joint tree is not connected to " + robot.links[0].name)
    return poses


def total_mass_props(robot):
    """Whole-body mass properties in the root frame (what the loader's fixed-joint merge computes)."""
    poses = link_poses(robot)
    parts = [l.inertial.transformed(*poses[l.name]) for l in robot.links if l.inertial]
    return combine(parts) if parts else None


# =====================================================================================================
# The models
# =====================================================================================================

def solid_box_inertial(mass, size, centre):
    return solid_box(size, centre).scaled_to(mass)


def zumo_robot():
    deg30 = PIXY_PITCH
    body_centre_z = CHASSIS_CLEARANCE + CHASSIS_BODY_HEIGHT / 2
    body_size = (CHASSIS_LENGTH, CHASSIS_BODY_WIDTH, CHASSIS_BODY_HEIGHT)

    # base_link: the brief fixes mass and COM (cells low in the tub); the inertia is that of the
    # chassis box volume, taken about the given COM.
    base = Link("base_link", [
        "Zumo 32U4 chassis tub with 4 AA NiMH cells and main board. Frame: x forward, y left, z up,",
        "origin on the floor under the chassis centre. docs/hardware.md §1, §15 (mass and COM EST)."],
        [Visual(("mesh", "zumo_chassis.obj"), "zumo_black")],
        [Collision("chassis", ("box", body_size), (0, 0, body_centre_z))],
        solid_box_inertial(CHASSIS_MASS, body_size, (0, 0, CHASSIS_COM_Z)))

    track_r = SPROCKET_DIAMETER / 2
    track_size = (AXLE_SPACING + SPROCKET_DIAMETER, TRACK_WIDTH, SPROCKET_DIAMETER)

    def track(side):
        return Link(side + "_track", [
            "%s silicone track: belt loop over two sprockets (docs/hardware.md §2). Contact = 3 spheres" % side,
            "on the floor (docs/hardware.md §15): several contacts per track are needed for skid steering."],
            [Visual(("mesh", "zumo_track.obj"), "track_silicone")],
            [Collision("%s_track_contact_%d" % (side, k), ("sphere", CONTACT_SPHERE_RADIUS),
                       (x, 0, CONTACT_SPHERE_RADIUS)) for k, x in enumerate(CONTACT_SPHERE_X)],
            solid_box_inertial(TRACK_MASS, track_size, (0, 0, track_r)))

    skirt = Link("skirt", [
        "Acrylic plate (z 0.040-0.043) and 5 mm foam-board skirt band (z 0.002-0.027) with the pointed",
        "wedge: circle r 0.069 + tangent triangle, apex 0.119 ahead (docs/hardware.md §14, §15).",
        "Collision: a cylinder of radius r (the circle) plus the wedge's triangular prism (a convex",
        "hull of 6 points): together exactly the outline, and exact and cheap for GJK."],
        [Visual(("mesh", "zumo_skirt.obj"), "skirt_foam"),
         Visual(("mesh", "zumo_acrylic_plate.obj"), "acrylic_clear")],
        [Collision("skirt_circle", ("cylinder", SKIRT_RADIUS, SKIRT_TOP_Z - SKIRT_BOTTOM_Z),
                   (0, 0, 0.5 * (SKIRT_TOP_Z + SKIRT_BOTTOM_Z))),
         Collision("skirt_wedge", ("mesh", "zumo_wedge_collision.obj"))],
        skirt_mass_props())

    mount_len = MOUNT_TOP_Z - MOUNT_BOTTOM_Z
    mount_size = (MOUNT_SIDE, MOUNT_SIDE, mount_len)
    mount = Link("pixy_mount", ["Camera post on the plate (EST)."],
                 [Visual(("box", mount_size), "mount_grey")],
                 [Collision("post", ("box", mount_size))],
                 solid_box_inertial(MOUNT_MASS, mount_size, (0, 0, 0)))

    marker = Link("marker", [
        "Robot colour marker (collar round the camera post) that the other robots' Pixys recognise.",
        "Saturated green rgba (0.10, 0.80, 0.10): in the Pixy chroma u=(R-G)/(R+G+B), v=(B-G)/(R+G+B)",
        "(docs/hardware.md §9) it sits at (u, v) = (-0.12, 0.52), far from the red pucks (0.83, 0.00) and",
        "from the grey screen and white foam (0, 0). See models/README.md."],
        [Visual(("cylinder", MARKER_RADIUS, MARKER_HEIGHT), "robot_marker")],
        [Collision("collar", ("cylinder", MARKER_RADIUS, MARKER_HEIGHT))],
        solid_cylinder(MARKER_RADIUS, MARKER_HEIGHT, (0, 0, 0)).scaled_to(MARKER_MASS))

    pixy_box_centre_x = (LENS_LENGTH) / 2   # the 0.036 deep box spans the board stack and the lens
    pixy = Link("pixy", [
        "Pixy CMUcam5 (docs/hardware.md §8): x = viewing direction. Board stack centred on the origin, lens",
        "in front; mounted 0.12 m high, 0.05 m ahead, pitched 30 deg down (docs/hardware.md §8, §15, EST)."],
        [Visual(("mesh", "pixy_cmucam5.obj"), "pixy_dark")],
        [Collision("camera", ("box", (PIXY_DEPTH, PIXY_WIDTH, PIXY_HEIGHT)), (pixy_box_centre_x, 0, 0))],
        pixy_mass_props())

    optical = Link("pixy_optical", [
        "Camera optical frame at the lens front: z = viewing direction, x = image right, y = image down."])
    proximity = Link("proximity_front", ["Front IR proximity sensor frame, x forward (EST position)."])
    line_sensors = [Link("line_sensor_dn%d" % (k + 1), [
        "Down-facing line/light sensor DN%d (docs/hardware.md §5, §15), z pointing down at the screen." % (k + 1)])
        for k in range(len(LINE_SENSOR_Y))]

    links = [base, track("left"), track("right"), skirt, mount, marker, pixy, optical, proximity] + line_sensors
    joints = [
        Joint("base_link", "left_track", (0, TRACK_GAUGE / 2, 0)),
        Joint("base_link", "right_track", (0, -TRACK_GAUGE / 2, 0)),
        Joint("base_link", "skirt"),
        Joint("base_link", "pixy_mount", (PIXY_POSITION[0], 0, (MOUNT_BOTTOM_Z + MOUNT_TOP_Z) / 2)),
        Joint("base_link", "marker", (PIXY_POSITION[0], 0, MARKER_CENTRE_Z)),
        Joint("base_link", "pixy", PIXY_POSITION, (0, deg30, 0)),
        Joint("pixy", "pixy_optical", (PIXY_BODY_DEPTH / 2 + LENS_LENGTH, 0, 0),
              (-math.pi / 2, 0, -math.pi / 2)),
        Joint("base_link", "proximity_front", PROXIMITY_FRONT_POSITION),
    ] + [Joint("base_link", "line_sensor_dn%d" % (k + 1), (LINE_SENSOR_X, y, LINE_SENSOR_Z), (math.pi, 0, 0))
         for k, y in enumerate(LINE_SENSOR_Y)]
    header = ["Pololu Zumo 32U4 with acrylic plate, foam-board wedge skirt, Pixy CMUcam5 and colour marker",
              "(Vardy & Ibrahim swarm). SI units. Sources: docs/hardware.md."]
    robot = Robot("zumo32u4", header, links, joints)
    check_zumo_frames(robot)
    return robot


def skirt_band_and_plate():
    """Foam band = outer prism − inner prism at the foam's volume density; the plate = outline prism
    carrying the rest of the 50 g budget. A full 3 mm acrylic plate would weigh ≈ 61 g, so the budget
    implies cut-outs (post, cables, screws): the plate's effective density is scaled, its shape kept."""
    outer, inner = skirt_outline().points, skirt_inner_outline().points
    foam_density = FOAM_AREAL_DENSITY / SKIRT_BAND_THICKNESS
    band = combine([solid_prism(outer, SKIRT_BOTTOM_Z, SKIRT_TOP_Z, foam_density),
                    cavity(solid_prism(inner, SKIRT_BOTTOM_Z, SKIRT_TOP_Z, foam_density))])
    plate = solid_prism(outer, PLATE_BOTTOM_Z, PLATE_BOTTOM_Z + PLATE_THICKNESS, ACRYLIC_DENSITY)
    return band, plate.scaled_to(SKIRT_MASS - band.mass), plate.mass


def skirt_mass_props():
    band, plate, _ = skirt_band_and_plate()
    return combine([band, plate])


def pixy_mass_props():
    """Board stack box centred on the origin plus the lens cylinder in front of it."""
    body = solid_box((PIXY_BODY_DEPTH, PIXY_WIDTH, PIXY_HEIGHT), (0, 0, 0))
    lens = solid_cylinder(LENS_DIAMETER / 2, LENS_LENGTH, (PIXY_BODY_DEPTH / 2 + LENS_LENGTH / 2, 0, 0), 0)
    return combine([body.scaled_to(PIXY_MASS - PIXY_LENS_MASS), lens.scaled_to(PIXY_LENS_MASS)])


def check_zumo_frames(robot):
    """Pin down the rotation conventions the brief asks to verify."""
    poses = link_poses(robot)
    close = lambda a, b: all(abs(x - y) < 1e-12 for x, y in zip(a, b))
    r_pixy = poses["pixy"][0]
    s, c = math.sin(PIXY_PITCH), math.cos(PIXY_PITCH)
    assert close(mat_vec(r_pixy, (1, 0, 0)), (c, 0, -s)), "pixy +x must look forward-down"
    r_opt = poses["pixy_optical"][0]
    assert close(mat_vec(r_opt, (0, 0, 1)), mat_vec(r_pixy, (1, 0, 0))), "optical z = viewing direction"
    assert close(mat_vec(r_opt, (1, 0, 0)), (0, -1, 0)), "optical x = image right = robot −y"
    assert close(mat_vec(r_opt, (0, 1, 0)), mat_vec(r_pixy, (0, 0, -1))), "optical y = image down"
    for k in range(len(LINE_SENSOR_Y)):
        assert close(mat_vec(poses["line_sensor_dn%d" % (k + 1)][0], (0, 0, 1)), (0, 0, -1))


def puck_robot(part, props):
    h = part.height
    link = Link("puck", [
        "%s, red ABS (docs/hardware.md §13). Origin on the floor at the footprint centre." % part.title,
        "Collision: the body box only. Studs are omitted: they matter only for stacking, which the",
        "swarm never does, and a plain box is the cheapest and most stable Bullet contact.",
        "Inertial: moulded shell (walls 1.2 mm, top 1.0 mm, studs, underside tubes), ABS 1050 kg/m3."],
        [Visual(("mesh", part.name + ".obj"), "puck_red")],
        [Collision("body", ("box", (part.side, part.side, h)), (0, 0, h / 2))],
        props)
    header = ["%s puck, %.1f x %.1f x %.1f mm + studs. Sources: docs/hardware.md §13."
              % (part.title, part.side * 1e3, part.side * 1e3, h * 1e3)]
    return Robot(part.name, header, [link], [])


def arena_robot():
    root = Link("arena", [
        "Arena frame: origin at the screen's bottom-left corner, x along the long edge, y along the",
        "short edge, screen surface at z = 0. Static: no inertial anywhere (mass 0)."])
    screen = Link("screen", [
        "Active area %.3f x %.3f m (docs/hardware.md §11). Collision top face exactly z = 0, footprint" % (
            SCREEN_W, SCREEN_H),
        "exactly [0, W] x [0, H]. The visual quad carries texcoords u = x/W, v = y/H for the field image."],
        [Visual(("mesh", "tv_screen.obj"), "tv_screen")],
        [Collision("screen_slab", ("box", (SCREEN_W, SCREEN_H, SCREEN_COLLISION_DEPTH)),
                   (SCREEN_W / 2, SCREEN_H / 2, -SCREEN_COLLISION_DEPTH / 2))])
    panel = Link("panel", ["TV body under the screen: %.2f m bezel, %.2f m thick (EST). Visual only." % (
        BEZEL, PANEL_DEPTH)], [Visual(("mesh", "tv_panel.obj"), "tv_panel")])
    walls, joints = [], [Joint("arena", "screen"), Joint("arena", "panel")]
    for name, centre, size in wall_boxes():
        # The collision box reaches down to the bottom of the screen slab: a puck wedged into a
        # corner and pushed into the wall was pushed out downwards, where nothing is under the
        # wall, and fell through (2 of 960 skirt-bench trials, worlds/skirt/README.md).
        below = SCREEN_COLLISION_DEPTH
        collision_size = (size[0], size[1], size[2] + below)
        walls.append(Link(name, ["Wall %.2f m thick, %.2f m high (docs/hardware.md §15 EST), inner face on the "
                                 "screen edge; its collision box reaches %.2f m below the screen."
                                 % (WALL_THICKNESS, WALL_HEIGHT, below)],
                          wall_segments(size),
                          [Collision(name, ("box", collision_size), (0, 0, -below / 2))]))
        joints.append(Joint("arena", name, centre))
    header = ["LG 75UK6190 television lying flat as the arena floor, with walls (Vardy & Ibrahim).",
              "Sources: docs/hardware.md §11, §15."]
    return Robot("lg_75uk6190", header, [root, screen, panel] + walls, joints)


# =====================================================================================================
# Mesh catalogue: file, builder, must-be-watertight, what, key dimensions, source, OBJ header frame
# =====================================================================================================

def mesh_catalogue():
    lego = []
    for p in LEGO_PARTS:
        lego.append((p.name + ".obj", lambda p=p: lego_mesh(p), False,
                     p.title + " visual, with studs",
                     "%.1f × %.1f × %.1f mm + %d studs Ø %.1f × %.1f mm" % (
                         p.side * 1e3, p.side * 1e3, p.height * 1e3, p.studs ** 2, STUD_DIAMETER * 1e3,
                         STUD_HEIGHT * 1e3),
                     "§13 (H: pitch, heights, stud; part choice EST)",
                     "puck frame: origin on the floor at the footprint centre, z up"))
    return [
        ("zumo_chassis.obj", zumo_chassis_mesh, False,
         "Zumo chassis tub + main board + component block (visual of base_link)",
         "tub 86 × 72 × 30 mm, underside 5 mm up; PCB 1.6 mm; top of stack 40 mm",
         "§1 (M length, L height 38–40), §2 (M gauge − track), §15 (L/EST box, clearance)",
         "robot frame: x forward, y left, z up, origin on the floor under the chassis centre"),
        ("zumo_track.obj", zumo_track_mesh, False,
         "Silicone track belt loop with two sprockets (visual of left_track/right_track)",
         "stadium 85.5 × 13 × 37.5 mm, sprocket Ø 37.5 mm at x = ±24 mm, bottom at z = 0",
         "§2 (M sprocket Ø, axle spacing; L width); belt/sprocket detail EST",
         "track frame: centred on the track (y = ±0.0425 m in the robot), origin on the floor"),
        ("zumo_skirt.obj", zumo_skirt_band_mesh, True,
         "Foam-board skirt band following the wedge outline (visual of skirt)",
         "r 69 mm + tangent wedge, apex 119 mm; 5 mm thick; z 2–27 mm",
         "§14 (H model, L size), §15 (EST band)",
         "robot frame"),
        ("zumo_acrylic_plate.obj", zumo_plate_mesh, True,
         "Clear acrylic plate, the outline filled (visual of skirt, transparent material)",
         "same outline; 3 mm thick; z 40–43 mm",
         "§14 (L outline), §1 (EST 2–3 mm acrylic)",
         "robot frame"),
        ("zumo_wedge_collision.obj", zumo_wedge_collision_mesh, True,
         "Triangular prism of the wedge (collision of skirt with a cylinder of radius r; used as a convex hull)",
         "apex (119, 0) mm, tangent points (40, ±56.2) mm; z 2–27 mm",
         "§14 (L), §15 (EST)",
         "robot frame"),
        ("pixy_cmucam5.obj", pixy_mesh, False,
         "Pixy CMUcam5 board stack + lens (visual of pixy)",
         "box 24 (x) × 53 × 51 mm centred on the origin + lens Ø 14 × 12 mm along +x",
         "§8 (M: 53 × 51 × 36 mm overall); lens split EST",
         "pixy frame: x = viewing direction, y left, z up (before the 30° pitch)"),
    ] + lego + [
        ("tv_screen.obj", tv_screen_mesh, False,
         "TV active area: one quad with texcoords, the field image is drawn on it (visual of screen)",
         "1649 × 928 mm at z = 0; vt (0,0) at (0,0), (1,1) at (W,H); normal +z",
         "§11 (M geometry / L 74.5\" viewable diagonal)",
         "arena frame: origin at the screen's bottom-left corner, x long edge, y short edge, screen z = 0"),
        ("tv_panel.obj", tv_panel_mesh, False,
         "TV body under the screen, top is a bezel ring around the active area (visual of panel)",
         "1669 × 948 × 60 mm (10 mm bezel), z −60…0 mm",
         "§11 (M active area); bezel and depth EST",
         "arena frame"),
    ]


def write_file(path, text):
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


# =====================================================================================================
# README
# =====================================================================================================

def chroma(rgb):
    """Pixy chroma (docs/hardware.md §9): u = (R − G)/(R + G + B), v = (B − G)/(R + G + B)."""
    r, g, b = rgb[:3]
    s = r + g + b
    return ((r - g) / s, (b - g) / s)


def marker_chroma_note():
    m, p, grey = chroma(MATERIALS["robot_marker"]), chroma(MATERIALS["puck_red"]), (0.0, 0.0)
    blue = chroma((0.10, 0.25, 0.90))
    dist = lambda a, b: math.hypot(a[0] - b[0], a[1] - b[1])
    return (
        "The robot marker (`marker` link, material `robot_marker`, rgba (0.10, 0.80, 0.10, 1)) is a "
        "saturated green, chosen to lie far from the red pucks in the Pixy's chroma plane "
        "u = (R−G)/(R+G+B), v = (B−G)/(R+G+B) (docs/hardware.md §9): marker (u, v) = (%.2f, %.2f), puck "
        "rgba (0.80, 0.05, 0.05) → (%.2f, %.2f), distance %.2f; the grey/white screen and the white foam "
        "skirt sit at (0, 0), distance %.2f from the marker. "
        "(A saturated blue (0.10, 0.25, 0.90) → (%.2f, %.2f) lies only %.2f from red and %.2f from grey; "
        "the paper does not publish the marker colour, docs/hardware.md §15.)"
        % (m[0], m[1], p[0], p[1], dist(m, p), dist(m, grey), blue[0], blue[1], dist(blue, p),
           dist(blue, grey)))


def skirt_budget_note():
    band, plate, full_plate_mass = skirt_band_and_plate()
    return (
        "Zumo link budget (kg): base_link 0.25 (chassis, cells, board; COM z 0.015, docs/hardware.md §1 EST; "
        "inertia of the 86 × 72 × 30 mm box about that COM), tracks 2 × 0.005, skirt 0.05 = foam band "
        "%.4f (0.3 kg/m² foam board, §14) + acrylic plate %.4f (a full 3 mm plate at %.0f kg/m³ would be "
        "%.4f, so the budget implies ≈ %.0f %% cut-outs; shape kept, density scaled), pixy_mount 0.005, "
        "pixy 0.027 (§8; lens 0.003 of it, EST), marker 0.005. The whole robot's COM (z ≈ 0.028 m) is "
        "above docs/hardware.md §15's 0.018 m EST because the 27 g Pixy sits at 0.12 m and the "
        "plate at 0.04 m on top of the 0.015 m chassis COM. Lego masses: ABS 1050 kg/m³ over the moulded "
        "shell (walls 1.2 mm, top 1.0 mm, solid studs, underside tubes OD 6.51 / ID 4.8 mm), not a solid "
        "box, so the COM is above mid-height."
        % (band.mass, plate.mass, ACRYLIC_DENSITY, full_plate_mass, 100 * (1 - plate.mass / full_plate_mass)))


def readme_text(mesh_rows, mass_rows):
    out = [
        "# models/: meshes of the zumotwin robot, pucks and arena",
        "",
        "**Generated** by `models/generate.py` (Python 3, stdlib only), together with every URDF in `urdf/`.",
        "Do not edit the OBJ, URDF or this README by hand: change the generator and run, from the repository",
        "root,",
        "",
        "    python3 models/generate.py",
        "",
        "Output is bit-identical on every run. Units are metres, z up, right-handed. Every OBJ starts with",
        "comment lines naming its frame and the sources of its dimensions; all carry `vn` normals (flat on",
        "planar faces, smooth on curved ones), `tv_screen.obj` also `vt` texture coordinates. Each OBJ is one",
        "object without groups or materials: the colour comes from the URDF `<material>`. Sections (§) and",
        "confidence letters (H, M, L, EST) refer to `docs/hardware.md`.",
        "",
        "## Meshes",
        "",
        "| File | What it is | Key dimensions | Source (docs/hardware.md section, confidence) | Regenerate |",
        "|---|---|---|---|---|",
    ]
    for name, what, dims, source in mesh_rows:
        out.append("| `%s` | %s | %s | %s | `python3 models/generate.py` |" % (name, what, dims, source))
    out += [
        "",
        "Primitives instead of meshes: `pixy_mount` (box 12 × 12 × %.0f mm), `marker` (cylinder r 25 × 35 mm)," % ((MOUNT_TOP_Z - MOUNT_BOTTOM_Z) * 1000),
        "the four arena walls (boxes 20 mm thick, 30 mm high) and all collision shapes except the skirt.",
        "",
        "## URDFs",
        "",
        "| URDF | Robot name | Links |",
        "|---|---|---|",
        "| `urdf/zumo32u4.urdf` | zumo32u4 | base_link, left_track, right_track, skirt, pixy_mount, marker, "
        "pixy, pixy_optical, proximity_front, line_sensor_dn1…dn5 (all fixed joints) |",
        "| `urdf/lego_4x4_brick.urdf` | lego_4x4_brick | puck |",
        "| `urdf/lego_2x2_brick.urdf` | lego_2x2_brick | puck |",
        "| `urdf/lego_4x4_plate.urdf` | lego_4x4_plate | puck |",
        "| `urdf/lg_75uk6190.urdf` | lg_75uk6190 | arena, screen, panel, wall_south, wall_north, wall_west, "
        "wall_east (static, no `<inertial>`) |",
        "",
        "## Mass properties",
        "",
        "Computed by the generator from simple solids (boxes, cylinders, polygon prisms, hollow parts as solid",
        "minus solid) with the parallel-axis theorem; written into each link's `<inertial>`. Whole-body values",
        "(all fixed-joint links merged, in the URDF root frame; inertia about the COM):",
        "",
        "| URDF | Mass [kg] | COM x, y, z [m] | Ixx, Iyy, Izz about COM [kg m²] |",
        "|---|---|---|---|",
    ]
    out += ["| `%s` | %s | %s | %s |" % row for row in mass_rows]
    out += [
        "",
        skirt_budget_note(),
        "",
        "## Marker colour",
        "",
        marker_chroma_note(),
        "",
        "## Conventions worth knowing",
        "",
        "- Robot frame: x forward, y left, z up, origin on the floor under the chassis centre. Tracks at",
        "  y = ±0.0425 m; three contact spheres r 0.004 m per track at x = −0.024, 0, +0.024 m, touching z = 0.",
        "- `pixy`: body centre (%.3f, 0, %.3f) m, rpy (0, +30°, 0): +30° about +y maps +x to" % (PIXY_POSITION[0], PIXY_POSITION[2]),
        "  (cos 30°, 0, −sin 30°), i.e. the camera looks forward-down. `pixy_optical` at the lens front",
        "  (0.024, 0, 0) in the pixy frame, rpy (−90°, 0, −90°): z = viewing direction, x = image right,",
        "  y = image down. The generator asserts these.",
        "- `line_sensor_dn1…dn5`: x 0.045, z 0.0035, y +0.045, +0.010, 0, −0.010, −0.045 m, rpy (π, 0, 0)",
        "  (z points down at the screen).",
        "- The acrylic plate (z 0.040–0.043) extends to the wedge apex and lies in the lower half of the",
        "  robot's own Pixy view (the apex is ≈ 27° below horizontal from the lens, the optical axis 30°):",
        "  it has its own visual and material `acrylic_clear` (alpha 0.3) so a renderer can blend it or skip",
        "  it by name; the real plate is clear.",
        "- Arena: origin at the screen's bottom-left corner; screen collision box top face at z = 0 over",
        "  [0, W] × [0, H]; `tv_screen.obj` texcoords u = x/W, v = y/H (OBJ/OpenGL convention, v = 0 is the",
        "  bottom image row, so a loader that flips UVs, e.g. assimp `aiProcess_FlipUVs`, must account for",
        "  it). The TV body's top is a bezel ring around the active area, so no face is coplanar with the",
        "  screen quad.",
        "- Walls: inner faces exactly on the screen edges; south/north walls span x −0.02 … W + 0.02 m and",
        "  close the corners, west/east span y 0 … H. Visual boxes stand 0.03 m above the screen; the collision",
        "  boxes also reach 0.02 m below it (to the bottom of the screen slab), so a puck pushed into a wall",
        "  is pushed back out sideways, not down through the floor. Each wall's visual is a row of abutting",
        "  boxes at most %.2f m long (one collision box): the camera draws every visual at a level of detail" % WALL_VISUAL_SEGMENT,
        "  chosen by its distance (src/render/lod.hpp), so only the part of a wall near the lens is refined.",
        "",
        "## Choices the brief left open",
        "",
        "- The skirt link has two visuals, `zumo_skirt.obj` (white foam band) and `zumo_acrylic_plate.obj`",
        "  (clear plate), because a URDF visual has one material and the two parts need different colours.",
        "- `pixy` link origin = centre of the 24 mm deep board stack; the lens adds 12 mm in front, so the",
        "  0.036 m collision box is centred at x = +0.006 m in the pixy frame (spanning −0.012 … +0.024 m),",
        "  and `pixy_optical` sits at the lens front (0.024, 0, 0).",
        "- The camera post and the marker collar round it (z 0.0475–0.0825) stand 0.05 m ahead of the",
        "  centre, under the Pixy; the post's top ends inside the Pixy body. The collar stays below the",
        "  robot's own view and visible all round to the others. The Pixy pose was 0.10 m high at 0.01 m",
        "  until the OC2 diagnosis showed its view of the wedge apex blocked (docs/oc2-diagnosis.md §3).",
        "- The chassis visual adds the main-board PCB (1.6 mm) and a 60 × 50 mm component block up to",
        "  z = 0.040 m, which is where the acrylic plate rests (docs/hardware.md §1 height 38–40 mm, L).",
        "- Track visual: belt 2.5 mm thick, sprockets 10 mm wide just inside it (EST, visual only); the",
        "  track inertial is the 0.0855 × 0.013 × 0.0375 m box of 5 g.",
        "- Lego visuals are closed boxes plus studs (the open underside rests on the screen, never seen);",
        "  the mass properties do use the hollow shell with tubes.",
        "- Marker and post are URDF primitives (cylinder, box); walls are primitive boxes.",
    ]
    return "\n".join(out) + "\n"


# =====================================================================================================
# Main
# =====================================================================================================

def mesh_header(name, what, dims, source, frame):
    return [name + ": " + what,
            "Generated by models/generate.py - do not edit; re-run the generator.",
            "Units: metres. Frame: " + frame + ".",
            "Dimensions: " + dims + ".",
            "Source: docs/hardware.md " + source + ".",
            ""]


def main():
    self_test_mass_props()
    os.makedirs(MODELS_DIR, exist_ok=True)
    os.makedirs(URDF_DIR, exist_ok=True)

    mesh_rows = []
    for name, build, closed, what, dims, source, frame in mesh_catalogue():
        mesh = build()
        check_mesh(name, mesh, closed)
        write_file(os.path.join(MODELS_DIR, name), obj_text(mesh, mesh_header(name, what, dims, source, frame)))
        mesh_rows.append((name, what, dims, source))

    # The wedge prism must enclose exactly the triangle area × band height.
    r, big_l = SKIRT_RADIUS, WEDGE_APEX_X
    xt, yt = r * r / big_l, r * math.sqrt(big_l ** 2 - r ** 2) / big_l
    expected = 0.5 * (big_l - xt) * 2 * yt * (SKIRT_TOP_Z - SKIRT_BOTTOM_Z)
    assert abs(mesh_volume(zumo_wedge_collision_mesh()) / expected - 1) < 1e-9

    robots = [zumo_robot()] + [puck_robot(p, lego_mass_props(p)) for p in LEGO_PARTS] + [arena_robot()]
    mass_rows = []
    print("%-22s %10s   %-28s %s" % ("URDF", "mass [kg]", "COM x, y, z [m]", "Ixx, Iyy, Izz [kg m^2]"))
    for robot in robots:
        path = os.path.join(URDF_DIR, robot.name + ".urdf")
        write_file(path, urdf_text(robot))
        total = total_mass_props(robot)
        rel = "urdf/" + robot.name + ".urdf"
        if total is None:
            row = (rel, "0 (static)", "—", "—")
        else:
            com = tuple(0.0 if abs(c) < 5e-5 else c for c in total.com)   # no "-0.0000"
            row = (rel, "%.5f" % total.mass, "%.4f, %.4f, %.4f" % com,
                   "%.3e, %.3e, %.3e" % (total.inertia[0][0], total.inertia[1][1], total.inertia[2][2]))
        mass_rows.append(row)
        print("%-22s %10s   %-28s %s" % (robot.name, row[1], row[2], row[3]))

    write_file(os.path.join(MODELS_DIR, "README.md"), readme_text(mesh_rows, mass_rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())

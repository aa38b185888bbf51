#!/usr/bin/env python3
"""CalculiX (ccx) decks for tirevib's finite-element comparison (issue 14).

Writes a solid-element model of a rotating ring or free-edge cylindrical shell, runs `ccx`,
and labels every computed mode from its shape: circumferential wave number n, parity in x
(symmetric / antisymmetric), axial nodes of the radial displacement, forward / backward
(relative to the spin), and kind (bending / in-plane). Standard library only (Python 3.11+, for tomllib).

Model: 20-node bricks with reduced integration (C3D20R), `nr` elements through the
thickness, `nc` around, `nx` along the axis x; centre line r = a is a mesh surface (nr even);
or, at rest only, 8-node shells (S8R; rotating S8R decks give wrong frequencies in CalculiX
2.20 and are refused).
Elastic foundation k_z (radial) and k_phi (tangential) [N/m^3, per unit mid-surface area] as
two-node springs (SPRINGA) from the mid-surface nodes to fixed ground points, with positive
lumped weights (Simpson along x, equal shares along the circumference).
Rotation about the x axis: a geometrically nonlinear static step with the centrifugal load
(*DLOAD CENTRIF: hoop pre-stress and the spin's softening), a *FREQUENCY perturbation step
(STORAGE=YES), then *COMPLEX FREQUENCY, CORIOLIS (modal basis of that step). At rest only the
*FREQUENCY step. Frequencies are in the co-rotating frame, as tirevib's f_rotating_hz / f_hz.

Usage:
  python3 fe/tirevib_fe.py list
  python3 fe/tirevib_fe.py write CASE --mesh coarse --speed 100 --out DIR   # the .inp only
  python3 fe/tirevib_fe.py run CASE --mesh coarse --speeds 0,50,100 --out DIR [--csv FILE]
  python3 fe/tirevib_fe.py label DIR/JOB                                      # re-label results
"""

import argparse
import cmath
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tomllib

# ----------------------------------------------------------------------------------------------
# Cases: fe/cases/<name>.toml, read here and by the tirevib library (tirevib::fe_reference): a
# tyre-file section [ring] or [shell] with the model's parameters, and [fe] with the speeds
# [rad/s], the number of modes, and two meshes (the second finer).

CASE_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "cases")


def load_case(name):
    path = os.path.join(CASE_DIR, name + ".toml")
    if not os.path.exists(path):
        raise SystemExit(f"unknown case {name!r}; available: {', '.join(case_names())}")
    with open(path, "rb") as f:
        t = tomllib.load(f)
    fe = t["fe"]
    if "ring" in t:
        r = t["ring"]
        c = dict(a=r["radius"], h=r["thickness"], L=fe["length"], E=r["youngs_modulus"],
                 nu=fe["poisson_ratio"], rho=r["density"], kz=r["foundation_stiffness"], kphi=0.0)
        if r.get("pressure", 0.0) != 0.0:
            raise SystemExit(f"{path}: pressure is not modelled in the FE decks")
    else:
        s = t["shell"]
        c = dict(a=s["radius"], h=s["thickness"], L=s["length"], E=s["youngs_modulus"],
                 nu=s["poisson_ratio"], rho=s["density"], kz=s.get("foundation_radial", 0.0),
                 kphi=s.get("foundation_tangential", 0.0))
        if s.get("pressure", 0.0) != 0.0 or s.get("axial_tension", 0.0) != 0.0:
            raise SystemExit(f"{path}: pressure and axial pre-tension are not modelled in the FE decks")
    c.update(speeds=fe["speeds"], nmodes=fe["modes"], meshes={k: tuple(v) for k, v in fe["meshes"].items()},
             element=fe.get("element", "C3D20R"))
    if c["element"] not in ("C3D20R", "S8R"):
        raise SystemExit(f"{path}: element must be C3D20R or S8R, not {c['element']!r}")
    if c["element"] == "S8R" and any(v[1] != 1 for v in c["meshes"].values()):
        raise SystemExit(f"{path}: an S8R mesh has 1 element through the thickness")
    return c


def case_names():
    return sorted(f[:-5] for f in os.listdir(CASE_DIR) if f.endswith(".toml"))


class Cases(dict):
    def __missing__(self, name):
        self[name] = load_case(name)
        return self[name]


CASES = Cases()

# ----------------------------------------------------------------------------------------------
# Mesh: a lattice (i radial 0..2nr, j circumferential 0..2nc-1, periodic, k axial 0..2nx) of
# which the 20-node brick uses the points with at most one odd index.

# C3D20R node order as offsets (radial, circumferential, axial) in {-1, 0, 1}: local axes
# (xi, eta, zeta) = (r, theta, x) give a positive Jacobian (e_r x e_theta = e_x).
C3D20 = [
    (-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1),
    (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1),
    (0, -1, -1), (1, 0, -1), (0, 1, -1), (-1, 0, -1),
    (0, -1, 1), (1, 0, 1), (0, 1, 1), (-1, 0, 1),
    (-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0),
]


class Mesh:
    def __init__(self, a, h, L, nc, nr, nx):
        if nr % 2:
            raise SystemExit("nr must be even (the mid-surface r = a is a mesh surface)")
        self.a, self.h, self.L, self.nc, self.nr, self.nx = a, h, L, nc, nr, nx
        self.id = {}
        self.xyz = []
        for k in range(2 * nx + 1):
            for j in range(2 * nc):
                for i in range(2 * nr + 1):
                    if i % 2 + j % 2 + k % 2 <= 1:
                        self.id[(i, j, k)] = len(self.xyz) + 1
                        self.xyz.append(self.point(i, j, k))
        self.elements = []
        for ex in range(nx):
            for et in range(nc):
                for er in range(nr):
                    c = (2 * er + 1, 2 * et + 1, 2 * ex + 1)
                    self.elements.append(
                        [self.id[(c[0] + di, (c[1] + dj) % (2 * nc), c[2] + dk)] for di, dj, dk in C3D20]
                    )

    def radius(self, i):
        return self.a - self.h / 2 + self.h * i / (2 * self.nr)

    def angle(self, j):
        return 2 * math.pi * j / (2 * self.nc)

    def axial(self, k):
        return -self.L / 2 + self.L * k / (2 * self.nx)

    def point(self, i, j, k):
        r, t = self.radius(i), self.angle(j)
        return (self.axial(k), r * math.cos(t), r * math.sin(t))

    def mid_surface(self):
        """Mid-surface nodes (j, k, id, area weight [m^2])."""
        i = self.nr
        dx = self.L / self.nx
        dt = 2 * math.pi / self.nc
        out = []
        for k in range(2 * self.nx + 1):
            if k % 2:
                wx = 4 * dx / 6
            else:
                wx = dx / 6 * (1 if k in (0, 2 * self.nx) else 2)
            for j in range(2 * self.nc):
                node = self.id.get((i, j, k))
                if node is None:
                    continue
                wt = self.a * (dt if k % 2 else dt / 2)
                out.append((j, k, node, wx * wt))
        return out


class ShellMesh:
    """8-node shell elements (S8R) on the mid-surface r = a: a lattice (j circumferential
    0..2nc-1, periodic; k axial 0..2nx) of which the element uses the points with at most one
    odd index. CalculiX expands each S8R into a 20-node brick of the shell's thickness (one
    through the thickness, reduced integration) and reports the mid-surface displacements at
    the shell's own nodes, so the labelling below is the same as for the brick model."""

    # Node order (circumferential, axial) offsets: corners counter-clockwise about the outward
    # normal (e_theta x e_x = e_r), then the mid-side nodes 1-2, 2-3, 3-4, 4-1.
    S8 = [(-1, -1), (1, -1), (1, 1), (-1, 1), (0, -1), (1, 0), (0, 1), (-1, 0)]

    def __init__(self, a, h, L, nc, nx):
        self.a, self.h, self.L, self.nc, self.nr, self.nx = a, h, L, nc, 0, nx
        self.id = {}
        self.xyz = []
        for k in range(2 * nx + 1):
            for j in range(2 * nc):
                if j % 2 + k % 2 <= 1:
                    self.id[(0, j, k)] = len(self.xyz) + 1
                    self.xyz.append(self.point(0, j, k))
        self.elements = []
        for ex in range(nx):
            for et in range(nc):
                cj, ck = 2 * et + 1, 2 * ex + 1
                self.elements.append([self.id[(0, (cj + dj) % (2 * nc), ck + dk)] for dj, dk in self.S8])

    def angle(self, j):
        return 2 * math.pi * j / (2 * self.nc)

    def axial(self, k):
        return -self.L / 2 + self.L * k / (2 * self.nx)

    def point(self, i, j, k):
        t = self.angle(j)
        return (self.axial(k), self.a * math.cos(t), self.a * math.sin(t))

    def mid_surface(self):
        """Mid-surface nodes (j, k, id, area weight [m^2])."""
        return Mesh.mid_surface(self)


def make_mesh(c, mesh_name):
    nc, nr, nx = c["meshes"][mesh_name]
    if c["element"] == "S8R":
        return ShellMesh(c["a"], c["h"], c["L"], nc, nx)
    return Mesh(c["a"], c["h"], c["L"], nc, nr, nx)


# ----------------------------------------------------------------------------------------------
# Deck

# Soft springs in all three directions at every mid-surface node (per unit area: rho h (2 pi
# F_STAB)^2) hold the rigid-body motions of a free shell in the nonlinear static step of a
# rotating case. They put the rigid modes at about F_STAB and move an elastic mode at f by
# (F_STAB/f)^2/2 (4e-6 at 19 Hz).
F_STAB = 0.05
# Length of the springs to the fixed ground points [in units of a].
SPRING_LENGTH = 1.0


def fmt(v):
    return f"{v:.12e}"


def write_deck(case, mesh_name, speed, path):
    c = CASES[case]
    nc, nr, nx = c["meshes"][mesh_name]
    m = make_mesh(c, mesh_name)
    elem = c["element"]
    rot = speed != 0.0
    if elem == "S8R" and rot:
        # CalculiX 2.20 runs such a deck but its frequencies are wrong: the example shell on a
        # foundation (32 x 4 S8R) at 100 rad/s gave the n = 2 Rayleigh pair at 29.35 (backward)
        # and 39.74 Hz (forward), C3D20R bricks 49.18 and 23.71 Hz, as both shell theories.
        raise SystemExit(f"case {case}: S8R shells give wrong rotating frequencies in CalculiX; "
                         "use C3D20R bricks (2 through the thickness) for a speed other than 0")
    kstab = c["rho"] * c["h"] * (2 * math.pi * F_STAB) ** 2 if rot else 0.0
    out = []
    w = out.append
    w(f"** tirevib FE comparison: case {case}, mesh {mesh_name} ({nc} x {nr} x {nx} {elem}), "
      f"speed {speed} rad/s")
    w("** " + ", ".join(f"{k} = {c[k]}" for k in ("a", "h", "L", "E", "nu", "rho", "kz", "kphi")))
    w("*NODE, NSET=Nall")
    for n, (x, y, z) in enumerate(m.xyz, 1):
        w(f"{n}, {fmt(x)}, {fmt(y)}, {fmt(z)}")
    w(f"*ELEMENT, TYPE={elem}, ELSET=Eall")
    for e, nodes in enumerate(m.elements, 1):
        if elem == "S8R":
            w(f"{e}, " + ", ".join(map(str, nodes)))
        else:
            # 20 nodes: at most 16 entries per line, continuation lines allowed.
            w(f"{e}, " + ", ".join(map(str, nodes[:15])) + ",")
            w(", ".join(map(str, nodes[15:])))
    # Foundation and stabilisation springs: one ground node per spring.
    springs = {}  # stiffness -> list of (node, ground)
    ground = []
    next_node = len(m.xyz) + 1
    next_elem = len(m.elements) + 1
    length = SPRING_LENGTH * c["a"]
    for j, k, node, area in m.mid_surface():
        x, y, z = m.xyz[node - 1]
        t = m.angle(j)
        er, et, ex = (0.0, math.cos(t), math.sin(t)), (0.0, -math.sin(t), math.cos(t)), (1.0, 0.0, 0.0)
        for kk, d in ((c["kz"] + kstab, er), (c["kphi"] + kstab, et), (kstab, ex)):
            if kk <= 0.0:
                continue
            # Ground inside along -e_r for radial springs, ahead along e_t / e_x otherwise.
            sign = -1.0 if d is er else 1.0
            g = (x + sign * length * d[0], y + sign * length * d[1], z + sign * length * d[2])
            ground.append((next_node, g))
            springs.setdefault(f"{kk * area:.9e}", []).append((node, next_node))
            next_node += 1
    if ground:
        w("*NODE, NSET=Ngnd")
        for n, (x, y, z) in ground:
            w(f"{n}, {fmt(x)}, {fmt(y)}, {fmt(z)}")
        for s, (stiff, pairs) in enumerate(sorted(springs.items())):
            w(f"*ELEMENT, TYPE=SPRINGA, ELSET=Es{s}")
            for a, b in pairs:
                w(f"{next_elem}, {b}, {a}")
                next_elem += 1
            w(f"*SPRING, ELSET=Es{s}")
            w("")
            w(stiff)
        w("*BOUNDARY")
        w("Ngnd, 1, 3")
    w("*NSET, NSET=Nsens")
    sens = [node for j, k, node, _ in m.mid_surface() if j % 2 == 0]
    for i in range(0, len(sens), 12):
        w(", ".join(map(str, sens[i:i + 12])) + ",")
    w("*MATERIAL, NAME=M")
    w("*ELASTIC")
    w(f"{fmt(c['E'])}, {c['nu']}")
    w("*DENSITY")
    w(fmt(c["rho"]))
    if elem == "S8R":
        w("*SHELL SECTION, ELSET=Eall, MATERIAL=M")
        w(fmt(c["h"]))
    else:
        w("*SOLID SECTION, ELSET=Eall, MATERIAL=M")
    nm = c["nmodes"]
    if rot:
        w("*STEP, NLGEOM")
        w("*STATIC")
        w("*DLOAD")
        w(f"Eall, CENTRIF, {fmt(speed * speed)}, 0., 0., 0., 1., 0., 0.")
        w("*END STEP")
        w("*STEP, PERTURBATION")
        w("*FREQUENCY, STORAGE=YES")
        w(f"{nm}")
        w("*END STEP")
        w("*STEP, PERTURBATION")
        w("*COMPLEX FREQUENCY, CORIOLIS")
        w(f"{nm}")
        w("*NODE PRINT, NSET=Nsens")
        w("U")
        w("*END STEP")
    else:
        w("*STEP")
        w("*FREQUENCY")
        w(f"{nm}")
        w("*NODE PRINT, NSET=Nsens")
        w("U")
        w("*END STEP")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")
    return m


# ----------------------------------------------------------------------------------------------
# Results (.dat): eigenvalue tables and the displacements of the sensor nodes (mid-surface,
# every corner angle, every axial lattice row).

NUM = r"[-+]?\d*\.?\d+(?:[eE][-+]?\d+)?"


def parse_dat(path):
    """Returns (freqs_hz, shapes): shapes[i] maps node -> complex (ux, uy, uz)."""
    text = open(path).read().splitlines()
    tables = [i for i, line in enumerate(text) if "E I G E N V A L U E   O U T P U T" in line]
    if not tables:
        raise SystemExit(f"{path}: no eigenvalue output")
    complex_run = len(tables) > 1
    start = tables[-1]
    freqs = []
    for line in text[start + 1:]:
        f = re.findall(NUM, line)
        if len(f) in (4, 5) and re.match(r"\s+\d+\s", line):
            # Real step: no, eigenvalue, rad, cycles, imag. Complex step: no, rad, cycles, imag.
            freqs.append(float(f[3]) if len(f) == 5 else float(f[2]))
        elif freqs and not line.strip():
            break
    shapes = []
    cur = None
    part = 0
    for i, line in enumerate(text):
        if complex_run and i < start:
            continue
        if "R E A L   P A R T" in line:
            part = 0
        elif "I M A G I N A R Y   P A R T" in line:
            part = 1
        elif line.strip().startswith("displacements (vx,vy,vz)"):
            if not complex_run or part == 0:
                cur = {}
                shapes.append(cur)
        elif cur is not None:
            f = line.split()
            if len(f) == 4 and f[0].isdigit():
                node = int(f[0])
                u = [float(v) for v in f[1:]]
                if part == 0:
                    cur[node] = [complex(v, 0.0) for v in u]
                else:
                    cur[node] = [a + 1j * b for a, b in zip(cur[node], u)]
    shapes = shapes[: len(freqs)]
    if len(shapes) != len(freqs):
        raise SystemExit(f"{path}: {len(freqs)} frequencies but {len(shapes)} mode shapes")
    return freqs, shapes


# ----------------------------------------------------------------------------------------------
# Labelling. The sensor nodes sample u (axial), v (tangential), w (radial) of the mid-surface
# on every corner angle theta_j and every axial lattice row x_k. Per row and component the
# circumferential Fourier coefficients of e^{+i n theta} (A) and e^{-i n theta} (B) are taken;
# n is the harmonic with the most kinetic energy (a sensor-weighted sum over rows and
# components), and its share of the total is reported as `purity`.
#
# Direction: CalculiX's complex modes are u(t) = Re[(U_re + i U_im) e^{+i omega t}] with
# omega > 0, and the spin (CENTRIF about +x) turns +theta (y towards z). So a mode
# dominated by A e^{i(n theta + omega t)} travels towards -theta: backward; B: forward. Checked
# on the space-fixed tilt of the ring (n = 1, axial motion, f = Omega/2pi in the rotating
# frame, which must be backward) and on the Coriolis split (backward higher in the rotating
# frame at n >= 2, as in every ring and shell model).

MAX_N = 24


def label(case, mesh_name, speed, freqs, shapes):
    c = CASES[case]
    nc, nr, nx = c["meshes"][mesh_name]
    m = make_mesh(c, mesh_name)
    sens = [(j, k, node, area) for j, k, node, area in m.mid_surface() if j % 2 == 0]
    rows = sorted({k for _, k, _, _ in sens})
    rows_x = [m.axial(k) for k in rows]
    # Axial weights of the rows (Simpson, as the foundation springs).
    wrow = {}
    for j, k, node, area in m.mid_surface():
        wrow[k] = wrow.get(k, 0.0) + area
    out = []
    for idx, (f, s) in enumerate(zip(freqs, shapes), 1):
        # comp[k][n] = (A_u, B_u, A_v, B_v, A_w, B_w)
        coef = {k: [[0j] * 6 for _ in range(MAX_N + 1)] for k in rows}
        for j, k, node, _ in sens:
            t = m.angle(j)
            ux, uy, uz = s[node]
            ct, st = math.cos(t), math.sin(t)
            comps = (ux, -uy * st + uz * ct, uy * ct + uz * st)
            for n in range(MAX_N + 1):
                e = cmath.exp(-1j * n * t)
                for q in range(3):
                    coef[k][n][2 * q] += comps[q] * e / nc
                    coef[k][n][2 * q + 1] += comps[q] * e.conjugate() / nc
        energy = [0.0] * (MAX_N + 1)
        for k in rows:
            for n in range(MAX_N + 1):
                # n = 0: A and B are the same coefficient.
                per = sum(abs(z) ** 2 for z in coef[k][n]) * (0.5 if n == 0 else 1.0)
                energy[n] += wrow[k] * per
        total = sum(energy) or 1.0
        n = max(range(MAX_N + 1), key=lambda q: energy[q])
        ek = [0.0, 0.0, 0.0]  # kinetic shares u, v, w of harmonic n
        ea = eb = 0.0
        for k in rows:
            for q in range(3):
                a, b = coef[k][n][2 * q], coef[k][n][2 * q + 1]
                ek[q] += wrow[k] * (abs(a) ** 2 + abs(b) ** 2)
                ea += wrow[k] * abs(a) ** 2
                eb += wrow[k] * abs(b) ** 2
        es = sum(ek) or 1.0
        ek = [e / es for e in ek]
        # Radial profile W(x) of harmonic n: the dominant travelling component, phase-aligned.
        use_a = ea >= eb
        prof = [coef[k][n][4 if use_a else 5] for k in rows]
        # For n = 0 or standing modes (A ~ B) take the cos part: A + B.
        if n == 0 or speed == 0.0:
            prof = [coef[k][n][4] + coef[k][n][5] for k in rows]
        big = max(prof, key=abs)
        ph = big / abs(big) if abs(big) > 0 else 1.0
        real = [(z / ph).real for z in prof]
        amp = max(abs(v) for v in real) or 1.0
        sym = sum(abs(a - b) for a, b in zip(real, reversed(real))) / (len(real) * amp)
        anti = sum(abs(a + b) for a, b in zip(real, reversed(real))) / (len(real) * amp)
        parity = "symmetric" if sym <= anti else "antisymmetric"
        signs = [v for v in real if abs(v) > 1e-3 * amp]
        nodes = sum(1 for a, b in zip(signs, signs[1:]) if a * b < 0)
        if speed == 0.0 or n == 0:
            direction = "standing"
        else:
            direction = "backward" if use_a else "forward"
        locked = ek[2] / (n * n) if n > 0 else 0.0
        if f < 10 * F_STAB:
            kind = "rigid"
        elif ek[0] + max(ek[1] - locked, 0.0) > ek[2]:
            kind = "in-plane"
        else:
            kind = "bending"
        out.append(dict(
            case=case, mesh=mesh_name, speed_rad_s=speed, mode=idx, f_hz=f, n=n, parity=parity,
            axial_nodes=nodes, direction=direction, kind=kind,
            u_share=round(ek[0], 6), v_share=round(ek[1], 6), w_share=round(ek[2], 6),
            purity=round(energy[n] / total, 6),
            travelling=round(abs(ea - eb) / ((ea + eb) or 1.0), 6),
        ))
    return out


FIELDS = ["case", "mesh", "speed_rad_s", "mode", "f_hz", "n", "parity", "axial_nodes", "direction",
          "kind", "u_share", "v_share", "w_share", "purity", "travelling"]


# ----------------------------------------------------------------------------------------------
# Running

def job_name(case, mesh_name, speed):
    return f"{case}-{mesh_name}-w{speed:g}"


def run_job(case, mesh_name, speed, out_dir, threads):
    os.makedirs(out_dir, exist_ok=True)
    job = job_name(case, mesh_name, speed)
    write_deck(case, mesh_name, speed, os.path.join(out_dir, job + ".inp"))
    ccx = shutil.which("ccx")
    if ccx is None:
        raise SystemExit("ccx (CalculiX) is not on PATH")
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), CCX_NPROC_EQUATION_SOLVER=str(threads))
    with open(os.path.join(out_dir, job + ".log"), "w") as log:
        r = subprocess.run([ccx, "-i", job], cwd=out_dir, stdout=log, stderr=subprocess.STDOUT, env=env)
    if r.returncode != 0:
        raise SystemExit(f"ccx failed for {job} (exit {r.returncode}); see {out_dir}/{job}.log")
    freqs, shapes = parse_dat(os.path.join(out_dir, job + ".dat"))
    return label(case, mesh_name, speed, freqs, shapes)


def write_csv(rows, path):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=FIELDS, lineterminator="\n")
        wr.writeheader()
        for r in rows:
            wr.writerow({k: (f"{r[k]:.6f}" if k == "f_hz" else r[k]) for k in FIELDS})
    os.replace(tmp, path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("list", help="list the cases and meshes")
    w = sub.add_parser("write", help="write one deck")
    w.add_argument("case")
    w.add_argument("--mesh", default="coarse")
    w.add_argument("--speed", type=float, default=0.0)
    w.add_argument("--out", default=".")
    r = sub.add_parser("run", help="write, run and label decks; print or write the CSV")
    r.add_argument("case")
    r.add_argument("--mesh", action="append", help="mesh name (repeatable; default: all)")
    r.add_argument("--speeds", help="comma-separated rad/s (default: the case's)")
    r.add_argument("--out", default="fe-work")
    r.add_argument("--csv", help="write the labelled modes here (default: stdout)")
    r.add_argument("--threads", type=int, default=1,
                   help="OMP threads for ccx (default 1: with 2 threads the complex-frequency "
                        "results near the rigid modes and the number of modes returned varied "
                        "between runs; with 1 they are reproducible)")
    lb = sub.add_parser("label", help="label an existing result (CASE MESH SPEED DATFILE)")
    lb.add_argument("case")
    lb.add_argument("mesh")
    lb.add_argument("speed", type=float)
    lb.add_argument("dat")
    a = ap.parse_args(argv)
    if a.cmd == "list":
        for name in case_names():
            c = CASES[name]
            meshes = ", ".join(f"{k} {v[0]}x{v[1]}x{v[2]}" for k, v in c["meshes"].items())
            print(f"{name}: a={c['a']} h={c['h']} L={c['L']} E={c['E']} nu={c['nu']} rho={c['rho']} "
                  f"kz={c['kz']} kphi={c['kphi']} speeds={c['speeds']} modes={c['nmodes']}; meshes {meshes}")
        return
    CASES[a.case]  # an unknown case stops here with the list of cases
    if a.cmd == "write":
        os.makedirs(a.out, exist_ok=True)
        path = os.path.join(a.out, job_name(a.case, a.mesh, a.speed) + ".inp")
        write_deck(a.case, a.mesh, a.speed, path)
        print(path)
        return
    if a.cmd == "label":
        freqs, shapes = parse_dat(a.dat)
        rows = label(a.case, a.mesh, a.speed, freqs, shapes)
    else:
        meshes = a.mesh or list(CASES[a.case]["meshes"])
        speeds = [float(s) for s in a.speeds.split(",")] if a.speeds else CASES[a.case]["speeds"]
        rows = []
        for mesh_name in meshes:
            for speed in speeds:
                rows += run_job(a.case, mesh_name, speed, a.out, a.threads)
                print(f"done: {a.case} {mesh_name} {speed} rad/s", file=sys.stderr)
    if getattr(a, "csv", None):
        write_csv(rows, a.csv)
    else:
        wr = csv.DictWriter(sys.stdout, fieldnames=FIELDS, lineterminator="\n")
        wr.writeheader()
        for r in rows:
            wr.writerow(r)


if __name__ == "__main__":
    main()

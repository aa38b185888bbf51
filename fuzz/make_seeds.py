#!/usr/bin/env python3
"""Write the starting inputs of the fuzz targets (fuzz/seeds/TARGET/) and the issue-13
reproducers (fuzz/regressions/TARGET/issue13-*). The model targets read their bytes as in
crates/tirevib-fuzz (Bytes): a u16 preset choice, one tag byte per field of each section in
sorted key order (0 = keep, 0x60 + 8 bytes = these f64 bits), then the settings.
The uff target reads its bytes as the text of a Universal File: its seeds are the example file
docs/examples/measured-belt.uff and small hand-made files with datasets 58, 15, 2411, 2420, 18
and 164.
Usage: cargo build --release && python3 fuzz/make_seeds.py"""
import os, struct, subprocess

ROOT = os.path.dirname(os.path.abspath(__file__))
u16 = lambda v: struct.pack('<H', v)
raw = lambda v: b'\x60' + struct.pack('<d', v)
KEYS = {
    'ring': ['density', 'foundation_stiffness', 'pressure', 'radius', 'thickness', 'youngs_modulus'],
    'shell': ['axial_tension', 'density', 'edge_conditions', 'foundation_radial', 'foundation_tangential',
              'length', 'poisson_ratio', 'pressure', 'radius', 'thickness', 'youngs_modulus'],
    'belt': ['a11', 'a12', 'a22', 'b11', 'b12', 'b22', 'eta_a', 'eta_b', 'g12', 'h12', 'mass_per_area',
             'pressure', 'radius', 'width'],
    'sidewall': ['eta_as', 'eta_bs', 'eta_theta', 'extensional_stiffness', 'form', 'height', 'k_theta',
                 'mass_per_length', 'mass_scale', 'radius', 'rim_offset'],
    'rolling': ['a0', 'a1', 'a2', 'contact_angle', 'linear_density', 'radius'],
}


def section(name, over):
    return b''.join(raw(over[k]) if k in over else b'\x00' for k in KEYS[name])


def wn(n):
    return b'\x00' + bytes([n])


def speed(u, neg=False):  # uniform over [-limit, limit]: u in [0, 1]
    return bytes([65 if neg else 64]) + u16(int(u * 65535))


def logr(u):
    return b'\x20' + u16(int(u * 65535))


def ring(preset=0, over={}, flag=0, ns=(2, 3, 5, 8), speeds=(0.5, 0.6), model=0, points=50):
    b = u16(preset) + section('ring', over) + bytes([flag]) + u16(len(ns) - 1)
    b += b''.join(wn(n) for n in ns) + u16(len(speeds) - 1)
    b += b''.join(speed(s) for s in speeds) + u16(model) + b'\x00' + u16(points)
    return b


def shell(over={}, ns=(9,), speeds=(0.5,), fmax=0.6, points=21):
    b = u16(0) + section('shell', over) + u16(len(ns) - 1) + b''.join(wn(n) for n in ns)
    b += u16(len(speeds) - 1) + b''.join(speed(s) for s in speeds) + logr(fmax) + u16(points)
    return b


def belt(preset=0, over_b={}, over_s={}, ns=(0, 2), fmax=0.65, count=5):
    b = u16(preset) + section('belt', over_b) + b'\x00' + section('sidewall', over_s)
    b += speed(0.5) + u16(0) + u16(30000) + u16(0) + u16(40000) + u16(len(ns) - 1)
    b += b''.join(wn(n) + b'\xff' for n in ns) + logr(fmax) + u16(count - 1)
    return b


def rolling(over={}, sp=0.5, fmax=0.75, points=21):
    return u16(0) + section('rolling', over) + speed(sp) + logr(fmax) + u16(points)


def write(sub, target, name, data):
    d = os.path.join(ROOT, sub, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), 'wb') as f:
        f.write(data if isinstance(data, bytes) else data.encode())


# Universal Files (fixed columns as crates/tirevib/src/identify/uff.rs reads them).
R = 0.346  # the radius of the belt of wrangler-fig13, so that the reads with its belt pass too
DELIM = '    -1\n'


def ds(number, records):
    return DELIM + f'{number:6}\n' + ''.join(r + '\n' for r in records) + DELIM


def ds164(length=1.0, force=1.0):
    return ds(164, [f'{1:10}{"SI":>20}{2:10}', f'{length:25.16E}{force:25.16E}{1.0:25.16E}'.replace('E', 'D'),
                    f'{273.15:25.16E}'.replace('E', 'D')])


def ds2411(nodes):  # (label, definition CS, displacement CS, (x, y, z))
    return ds(2411, [r for (k, d, u, p) in nodes
                     for r in (f'{k:10}{d:10}{u:10}{11:10}', ''.join(f'{v:25.16e}' for v in p))])


def ds15(nodes):
    return ds(15, [f'{k:10}{d:10}{u:10}{11:10}' + ''.join(f'{v:13.5E}' for v in p) for (k, d, u, p) in nodes])


def ds2420(systems):  # (label, type 0/1, rows of the matrix: X, Y, Z axes, origin)
    recs = [f'{1:10}', 'part']
    for (k, t, rows) in systems:
        recs += [f'{k:10}{t:10}{1:10}', f'CS{k}'] + [''.join(f'{v:25.16e}' for v in r) for r in rows]
    return ds(2420, recs)


def ds18(systems):  # (label, type, reference CS, origin, point on +X, point in the XZ plane)
    recs = []
    for (k, t, ref, o, px, pxz) in systems:
        recs += [f'{k:10}{t:10}{ref:10}{1:10}{1:10}', f'CS{k}', ''.join(f'{v:13.5E}' for v in o + px),
                 ''.join(f'{v:13.5E}' for v in pxz)]
    return ds(18, recs)


def ds58(rsp, ref, ys, f0=16.0, df=16.0, num=11, dtype=6, fs=None):
    """An FRF: complex values ys, evenly spaced from f0 by df, or at the frequencies fs (uneven)."""
    even = 0 if fs else 1
    recs = ['FRF', 'NONE', 'NONE', 'NONE', 'NONE',
            f'{4:5}{0:10}{0:5}{0:10} {"NONE":<10}{rsp[0]:10}{rsp[1]:4} {"NONE":<10}{ref[0]:10}{ref[1]:4}',
            f'{dtype:10}{len(ys):10}{even:10}{f0 if even else 0.0:13.5e}{df if even else 0.0:13.5e}{0.0:13.5e}']
    recs += [f'{t:10}{0:5}{0:5}{0:5} {"NONE":<20} {"NONE":<20}' for t in (18, num, 13, 0)]
    if dtype == 5:
        vals = [v for y in ys for v in (y.real, y.imag)] if even else [v for f, y in zip(fs, ys) for v in (f, y.real, y.imag)]
        recs += [''.join(f'{v:13.5E}' for v in vals[i:i + 6]) for i in range(0, len(vals), 6)]
    elif even:
        vals = [v for y in ys for v in (y.real, y.imag)]
        recs += [''.join(f'{v:20.11e}' for v in vals[i:i + 4]) for i in range(0, len(vals), 4)]
    else:
        recs += [f'{f:13.5e}{y.real:20.11e}{y.imag:20.11e}' for f, y in zip(fs, ys)]
    return ds(58, recs)


Y = [1e-3 + 2e-3j, 3e-3 - 1e-3j, -1e-3 + 5e-4j]
cart = [(1, 0, 0, (0.0, R, 0.0)), (2, 0, 0, (0.01, 0.0, R)), (3, 0, 0, (0.0, -R, 0.0))]
cyl = [(1, 2, 2, (R, 0.0, 0.0)), (2, 2, 2, (R, 90.0, 0.01)), (3, 2, 2, (R, 180.0, -0.01))]
cyl_rows = [(0, 1, 0), (0, 0, 1), (1, 0, 0), (0, 0, 0)]  # as measured-belt.uff: tyre axis along X
with open(os.path.join(ROOT, '..', 'docs', 'examples', 'measured-belt.uff')) as f:
    example = f.read()
uff = [
    example,
    # the example cut to its geometry and its first FRF, with 3 values
    example[:example.index(DELIM + '    58')] + ds58((1, 1), (1, 1), Y),
    ds164() + ds2411(cart) + ds58((1, 2), (1, 2), Y) + ds58((2, 3), (1, -2), Y, num=8)
    + ds58((3, -2), (1, 2), Y, f0=0.0, df=5.0, num=12),
    ds15(cyl) + ds18([(2, 1, 0, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0])])
    + ds58((1, 1), (1, 1), Y, dtype=5) + ds58((2, 2), (1, 1), Y, dtype=5, fs=[10.0, 20.0, 40.0]),
    ds2420([(2, 1, cyl_rows)]) + ds2411(cyl) + ds58((2, 3), (1, 1), Y, fs=[5.0, 7.5, 12.5]),
    ds2420([(5, 0, [(1, 0, 0), (0, 1, 0), (0, 0, 1), (0.0, 0.0, 0.0)])])
    + ds2411([(k, 5, 5, p) for (k, _, _, p) in cart]) + ds58((3, 2), (1, 2), Y),
    ds164(length=0.001) + ds2411(cart) + ds58((1, 2), (1, 2), Y),  # not SI: refused
    ds18([(3, 2, 0, [0.0] * 3, [1.0, 0.0, 0.0], [1.0, 0.0, 1.0])]) + ds2411(cart),  # spherical: refused
    DELIM + '   151\nheader of another dataset\n' + DELIM + ds2411(cart),  # skipped dataset, no FRF
    '',
]

seeds = {
    'ring': [b'', ring(), ring(preset=1), ring(flag=255), ring(model=2, ns=(1, 2, 40)),
             ring(speeds=(0.9999, 0.0001)), ring(over={'pressure': 0.0, 'foundation_stiffness': 0.0})],
    'shell': [b'', shell(), shell(ns=(0, 1, 16), fmax=0.55), shell(speeds=(0.5, 0.51), ns=(2, 3)),
              shell(over={'axial_tension': 100.0}), shell(over={'pressure': 2e5, 'foundation_radial': 1e6})],
    'belt': [b'', belt(), belt(preset=1), belt(ns=(1, 5, 30)), belt(fmax=0.7, count=6)],
    'rolling': [b'', rolling(), rolling(sp=0.6), rolling(fmax=0.8), rolling(sp=0.45)],
    'identify_csv': ['n,f_hz\n0,37.2\n2,81.5\n3,96.1\n4,112.0\n', 'f_hz,n,comment\n80,2,a\n95,3,b\n111,4,c\n',
                     'n,f_hz\n', 'n\n1\n', 'n,f_hz\n2,-1\n', 'n,f_hz\n2,80\n2,80\n2,80\n'],
    'uff': uff,
}
for t, items in seeds.items():
    for k, d in enumerate(items):
        write('seeds', t, f'seed-{k:02}', d)

TIREVIB = os.path.join(ROOT, '..', 'target', 'release', 'tirevib')  # built by cargo build --release
presets = subprocess.run([TIREVIB, 'presets'], capture_output=True, text=True, check=True).stdout.splitlines()[2:]
for name in [line.split()[0] for line in presets if line.strip()]:
    out = subprocess.run([TIREVIB, 'presets', '--show', name], capture_output=True, text=True)
    if out.returncode == 0 and '[' in out.stdout:
        write('seeds', 'tyre_toml', f'preset-{name}.toml', out.stdout)
write('seeds', 'tyre_toml', 'bad-key.toml', 'name = "x"\n[ring]\nradius = 0.3\npresure = 1\n')
write('seeds', 'tyre_toml', 'bad-type.toml', 'name = "x"\n[rolling]\na0 = "big"\n')
write('seeds', 'tyre_toml', 'nan.toml', 'name = "x"\n[ring]\nradius = nan\nthickness = 0.01\ndensity = 1100.0\n'
      'youngs_modulus = 5e8\npressure = 2e5\nfoundation_stiffness = 2e6\n')

# The reproducers of issue 13 (hangs, abort and panic of the landed binary), now refused by the
# physical bounds: each must end in a one-line error.
regress = {
    'ring': {'pressure-1.04e123': ring(over={'pressure': 1.04e123}), 'pressure-1e78': ring(over={'pressure': 1e78}),
             'thickness-1e-100': ring(over={'thickness': 1e-100})},
    'rolling': {'a1-4e127-a2-5e-324': rolling(over={'a1': 4.0e127, 'a2': 5e-324}),
                'a1-1e308': rolling(over={'a1': 1e308}), 'a1-minus-1e308': rolling(over={'a1': -1e308})},
    'shell': {'foundation-radial-1e308': shell(over={'foundation_radial': 1e308}),
              'radius-1e7': shell(over={'radius': 1e7}), 'youngs-1e-9': shell(over={'youngs_modulus': 1e-9}),
              'youngs-5e-324': shell(over={'youngs_modulus': 5e-324}), 'length-1e-308': shell(over={'length': 1e-308})},
}
for t, items in regress.items():
    for name, d in items.items():
        write('regressions', t, f'issue13-{name}', d)

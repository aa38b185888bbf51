#!/usr/bin/env python3
"""Write the starting inputs of the fuzz targets (fuzz/seeds/TARGET/) and the issue-13
reproducers (fuzz/regressions/TARGET/issue13-*). The model targets read their bytes as in
crates/tirevib-fuzz (Bytes): a u16 preset choice, one tag byte per field of each section in
sorted key order (0 = keep, 0x60 + 8 bytes = these f64 bits), then the settings.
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


seeds = {
    'ring': [b'', ring(), ring(preset=1), ring(flag=255), ring(model=2, ns=(1, 2, 40)),
             ring(speeds=(0.9999, 0.0001)), ring(over={'pressure': 0.0, 'foundation_stiffness': 0.0})],
    'shell': [b'', shell(), shell(ns=(0, 1, 16), fmax=0.55), shell(speeds=(0.5, 0.51), ns=(2, 3)),
              shell(over={'axial_tension': 100.0}), shell(over={'pressure': 2e5, 'foundation_radial': 1e6})],
    'belt': [b'', belt(), belt(preset=1), belt(ns=(1, 5, 30)), belt(fmax=0.7, count=6)],
    'rolling': [b'', rolling(), rolling(sp=0.6), rolling(fmax=0.8), rolling(sp=0.45)],
    'identify_csv': ['n,f_hz\n0,37.2\n2,81.5\n3,96.1\n4,112.0\n', 'f_hz,n,comment\n80,2,a\n95,3,b\n111,4,c\n',
                     'n,f_hz\n', 'n\n1\n', 'n,f_hz\n2,-1\n', 'n,f_hz\n2,80\n2,80\n2,80\n'],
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

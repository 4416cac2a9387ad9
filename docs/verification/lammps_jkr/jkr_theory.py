#!/usr/bin/env python3
"""JKR numbers for the head-on case of in.jkr_head_on (pure Python, no numpy).

Uses the formulas of LAMMPS 29Sep2021 src/GRANULAR/pair_granular.cpp (see README.md):
E* = 1/(2(1-nu^2)/E), LAMMPS 'jkr' coefficient = surface energy gamma, work of adhesion w = 2 gamma.
"""
import math

pi = math.pi
d, rho, E, nu, gamma = 50e-6, 2500.0, 1.0e7, 0.3, 0.03
w = 2 * gamma
R = d / 2
Rs = R * R / (R + R)                      # R* = R/2
Es = 1.0 / (2 * (1 - nu * nu) / E)        # E* = E/(2(1-nu^2))
m = rho * pi * d ** 3 / 6
ms = m / 2                                # m* = m/2


def a_of_delta(delta):
    """LAMMPS closed-form inversion (pair_granular.cpp lines 328-344)."""
    dR = delta * Rs
    R2, dR2 = Rs * Rs, dR * dR
    t0 = gamma * gamma * R2 * R2 * Es
    t1 = 27 * pi * pi * t0
    t2 = 8 * dR * dR2 * Es ** 3
    t3 = 4 * dR2 * Es
    s1 = max(0.0, t0 * (t1 + 2 * t2))
    arg = t1 + t2 + 3 * math.sqrt(3) * pi * math.sqrt(s1)
    t4 = math.copysign(abs(arg) ** (1 / 3), arg)
    t5 = t3 / t4 + t4 / Es
    t6 = math.sqrt(max(0.0, 2 * dR + t5))
    s3 = max(0.0, 4 * dR - t5 + 6 * math.sqrt(6) * gamma * pi * R2 / (Es * t6))
    return (t6 + math.sqrt(s3)) / math.sqrt(6)


def F_of_a(a):
    """Fne(a) (line 347): 4E*a^3/(3R*) - 2 pi a^2 sqrt(4 gamma E*/(pi a)), >0 repulsive."""
    return (4 / 3 * Es) * a ** 3 / Rs - 2 * pi * a * a * math.sqrt(4 * gamma * Es / (pi * a))


def delta_of_a(a):
    return a * a / Rs - 2 * math.sqrt(pi * gamma * a / Es)


def simpson(f, x0, x1, n=20000):
    h = (x1 - x0) / n
    s = f(x0) + f(x1)
    for i in range(1, n):
        s += (4 if i % 2 else 2) * f(x0 + i * h)
    return s * h / 3


Fc = 1.5 * pi * w * Rs
a0 = (9 * pi * w * Rs ** 2 / (2 * Es)) ** (1 / 3)
a_zero = (2 * pi * w * Rs ** 2 / Es) ** (1 / 3)          # a at delta = 0
a_f = (9 * pi * gamma * Rs ** 2 / (4 * Es)) ** (1 / 3)   # LAMMPS break radius = a0/4^(1/3)
d_po = delta_of_a(a_f)                                   # LAMMPS break overlap (negative)
a_c = a0 / 6 ** (2 / 3)                                  # displacement-controlled JKR separation
d_c = delta_of_a(a_c)
W = simpson(lambda x: -F_of_a(a_of_delta(x)), d_po, 0.0)  # energy lost per collision
v_cap = math.sqrt(2 * W / ms)

print(f"R* = {Rs:.6e} m   E* = {Es:.6e} Pa   m = {m:.6e} kg   m* = {ms:.6e} kg")
print(f"w = {w} J/m^2 (LAMMPS coefficient gamma = {gamma} J/m^2)")
print(f"pull-off force 1.5 pi w R* = {Fc:.6e} N")
print(f"a0 = {a0:.6e} m   a0^2/R* = {a0 ** 2 / Rs:.6e} m   zero-force overlap a0^2/(3R*) = {a0 ** 2 / (3 * Rs):.6e} m")
print(f"delta = 0: a = {a_zero:.6e} m, F = {F_of_a(a_zero):.6e} N (-8/9 Fc)")
print(f"LAMMPS break (force-controlled pull-off point): a = {a_f:.6e} m, delta = {d_po:.6e} m, F = {F_of_a(a_f):.6e} N")
print(f"displacement-controlled separation: a = {a_c:.6e} m, delta_c = {d_c:.6e} m, F = {F_of_a(a_c):.6e} N (-5/9 Fc)")
print(f"energy lost per collision W = {W:.6e} J -> capture speed sqrt(2W/m*) = {v_cap:.6e} m/s")
for v in (0.1, 0.12, 0.2):
    print(f"v = {v}: restitution sqrt(1 - (v_cap/v)^2) = {math.sqrt(1 - (v_cap / v) ** 2):.6f}")
KE = 0.5 * ms * 0.2 ** 2
lo, hi = 0.0, 2e-6
for _ in range(60):
    mid = 0.5 * (lo + hi)
    if simpson(lambda x: F_of_a(a_of_delta(x)), 0.0, mid, 4000) < KE:
        lo = mid
    else:
        hi = mid
print(f"v = 0.2: max overlap = {lo:.6e} m, force there = {F_of_a(a_of_delta(lo)):.6e} N")

#!/usr/bin/env python3
"""Writes scenes/heavy/*.toml, the heavy scenes of Singh and Narayanan's claims (IEEE TVCG 2010:
algebraic surfaces of order up to 50, Blinn's blobby with 75 spheres, "at better than interactive
rates"), so that the stand-ins can be read, checked and made again. Run from the repository root:
    python3 scripts/heavy-scenes.py
The expressions are generated here because they are long (the 75 terms of the blobby) or built
by a recurrence (the Chebyshev polynomial of degree 50); every number is printed with enough
digits to read back as the same double."""
import math
import os

OUT = os.path.join("scenes", "heavy")


def chebyshev(n, v, memo=None):
    """T_n(v) as an expression, by the doubling rules T_2k = 2 T_k^2 - 1 and
    T_2k+1 = 2 T_k T_k+1 - v from T_1 = v and T_2 = 2 v^2 - 1: degree 50 in 4 levels. The text
    repeats the shared T_k; the expression compiler names each once (common/expr/)."""
    if memo is None:
        memo = {}
    if n in memo:
        return memo[n]
    if n == 1:
        text = v
    elif n == 2:
        text = f"(2*{v}^2 - 1)"
    elif n % 2 == 0:
        text = f"(2*{chebyshev(n // 2, v, memo)}^2 - 1)"
    else:
        k = n // 2
        text = f"(2*{chebyshev(k, v, memo)}*{chebyshev(k + 1, v, memo)} - {v})"
    memo[n] = text
    return text


def write_scene(name, comment, eye, fov, march, light, surface, f, radius, material):
    """scenes/heavy/NAME.toml: the comment, then one camera looking at the origin, a 1280x720
    image, the [march] lines, one white light and one implicit surface in a bounding sphere."""
    text = comment.strip("\n") + f'''
name = "{name}"

[camera]
eye = {eye}
target = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
fov_y = {fov}

[image]
width = 1280
height = 720

[march]
{march.strip()}
test = "taylor"
refine = "ridders"
tolerance = 1e-5

[[light]]
position = {light}
color = [1.0, 1.0, 1.0]

[[surface]]
name = "{surface}"
f = "{f}"
bounds = {{ center = [0.0, 0.0, 0.0], radius = {radius} }}
material = {{ {material} }}
'''
    path = os.path.join(OUT, name + ".toml")
    with open(path, "w", encoding="utf-8") as out:
        out.write(text)
    print(path, len(text), "bytes")


def chmutov_50():
    f = " + ".join(chebyshev(50, v) for v in ("x", "y", "z")) + " + 1"
    write_scene("chmutov-50", f'''# An algebraic surface of order 50: the Chmutov surface T_50(x) + T_50(y) + T_50(z) + 1 = 0,
# T_50 the Chebyshev polynomial of degree 50, inside a ball of radius 0.6. Singh and Narayanan
# (IEEE TVCG 2010) claim algebraic surfaces "of order up to 50" at interactive rates; this is a
# fair stand-in because it is a genuine degree-50 polynomial in each coordinate (not a sum of
# 50th powers, which the compiler would reduce to a few squarings of a simple shape), its f has
# about 25 sign changes along every axis inside the ball, so the march must take small steps,
# and each evaluation is a hundred FP32 operations: the arithmetic binds, not the bytes.
# T_50 is written by the doubling rules (scripts/heavy-scenes.py), which keep it within
# float's reach for |v| <= 1 (the expanded polynomial has coefficients up to 2^49 and cancels
# catastrophically). Descartes' test is refused: f along a ray is of degree 50, above its 12.
''',
                [1.6, 1.2, 2.2], 30.0, "step = 0.004\nmax_steps = 512", [4.0, 5.0, 6.0], "chmutov", f,
                0.6, "color = [0.85, 0.65, 0.3]")


def fibonacci_sphere(n, radius, turn):
    golden = math.pi * (3 - math.sqrt(5))
    points = []
    for i in range(n):
        y = 1 - 2 * (i + 0.5) / n
        r = math.sqrt(1 - y * y)
        a = golden * i + turn
        points.append((radius * r * math.cos(a), radius * y, radius * r * math.sin(a)))
    return points


def blobby_75():
    # 75 blobs spaced evenly in the parameter of a trefoil knot, the (2, 3) torus knot of radii
    # 1 and 0.45: a string of pearls that merge into a knotted, beaded tube.
    centres = []
    for k in range(75):
        t = 2 * math.pi * k / 75
        ring = 1.0 + 0.45 * math.cos(3 * t)
        centres.append((ring * math.cos(2 * t), 0.45 * math.sin(3 * t), ring * math.sin(2 * t)))
    a, b, threshold = 80.0, 1.0, 0.5
    terms = [f"exp(-{a:g}*((x - {cx:.6f})^2 + (y - {cy:.6f})^2 + (z - {cz:.6f})^2))"
             for cx, cy, cz in centres]
    f = f"{threshold:g} - (" + " + ".join(terms) + ")"
    # Beyond distance d of every centre the field is below 75 exp(-a d^2); that is below the
    # threshold for d > sqrt(ln(75 b / T) / a).
    reach = math.sqrt(math.log(75 * b / threshold) / a)
    radius = max(math.sqrt(cx * cx + cy * cy + cz * cz) for cx, cy, cz in centres) + reach
    write_scene("blobby-75", f'''# Blinn's blobby molecule with 75 spheres (Blinn 1982): the field is a sum of 75 Gaussians
# b exp(-a r_k^2), r_k the distance to centre k, and the surface is where it equals the
# threshold T: f = T - sum_k b exp(-a r_k^2) (negative inside). Singh and Narayanan (IEEE TVCG
# 2010) claim 75-sphere blobbies at interactive rates. The centres are spaced along a trefoil
# knot (scripts/heavy-scenes.py), a = {a:g}, b = {b:g},
# T = {threshold:g}. Bounds: beyond a distance d of every centre the field is below 75 b
# exp(-a d^2), which is below T for d > sqrt(ln(75 b / T) / a) = {reach:.4f}; the bounding
# sphere is the farthest centre's distance plus that, {radius:.4f}. Every evaluation is 75
# exponentials: the special-function units bind, not the bytes. 225 transcendental operations
# in f, df/dt and the gradient together, within the cap of 256 (docs/input-limits.md).
''',
                [0.0, 2.5, 2.7], 40.0, "step = 0.04", [4.0, 6.0, 5.0], "blobby-75", f,
                f"{radius:.4f}", "color = [0.35, 0.6, 0.9], specular = 0.5, shininess = 48")


def ripples_8():
    # Eight plane waves of growing frequency on the unit sphere: directions on a Fibonacci
    # sphere, frequencies 3 to 10, phases spread over the circle.
    waves = []
    for k, (dx, dy, dz) in enumerate(fibonacci_sphere(8, 1.0, 0.5)):
        w = 3.0 + 1.0 * k
        phase = 2 * math.pi * k / 8
        waves.append(f"sin({w * dx:.5f}*x + {w * dy:.5f}*y + {w * dz:.5f}*z + {phase:.5f})")
    f = "x^2 + y^2 + z^2 - 1 + 0.08*(" + " + ".join(waves) + ")"
    write_scene("ripples-8", '''# The unit sphere rippled by eight plane waves: f = |p|^2 - 1 + 0.08 sum_k sin(w_k . p + phi_k),
# directions on a Fibonacci sphere, frequencies 3 to 10 (scripts/heavy-scenes.py). A cheap
# shape with expensive arithmetic: eight sines an evaluation, so the special-function units
# bind. |0.08 sum| <= 0.64 keeps |p|^2 within 1 -+ 0.64: the surface lies between radius 0.6
# and 1.28, inside the bounds. (Eight, not more: NVRTC spends about 0.15 s on each precise
# sine, and every scene's kernel is compiled in CI.)
''',
                [0.0, 0.8, 3.6], 40.0, "step = 0.05", [4.0, 5.0, 6.0], "ripples", f, 1.35,
                "color = [0.6, 0.8, 0.5]")


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    chmutov_50()
    blobby_75()
    ripples_8()

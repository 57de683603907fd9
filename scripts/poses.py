"""Rotation helpers the plotting and rendering scripts share.

Matrices are 3x3 nested lists (row-major); rotation vectors are axis * angle
[rad], as the run logs write them (obj_rx, obj_ry, obj_rz, ...).
"""

import math


def rodrigues(r):
    """The rotation matrix of rotation vector r (NaN in, NaN out)."""
    theta = math.sqrt(sum(c * c for c in r))
    if theta < 1e-12:
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    k = [c / theta for c in r]
    c, s, v = math.cos(theta), math.sin(theta), 1 - math.cos(theta)
    x, y, z = k
    return [[c + x * x * v, x * y * v - z * s, x * z * v + y * s],
            [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
            [z * x * v - y * s, z * y * v + x * s, c + z * z * v]]


def mat_mul(a, b):
    """The product a b."""
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transpose(a):
    """The transpose of a."""
    return [[a[j][i] for j in range(3)] for i in range(3)]


def mat_vec(a, v):
    """The product a v."""
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def log_so3(m):
    """The rotation vector of rotation matrix m."""
    c = max(-1.0, min(1.0, (m[0][0] + m[1][1] + m[2][2] - 1) / 2))
    t = math.acos(c)
    if t < 1e-9:
        return [0.0, 0.0, 0.0]
    s = 2 * math.sin(t)
    return [t * (m[2][1] - m[1][2]) / s, t * (m[0][2] - m[2][0]) / s, t * (m[1][0] - m[0][1]) / s]


def angle_between(a, b):
    """The angle [rad] of the rotation from rotation vector b to rotation vector a."""
    ra, rb = rodrigues(a), rodrigues(b)
    trace = sum(ra[i][j] * rb[i][j] for i in range(3) for j in range(3))  # tr(Ra Rb^T)
    return math.acos(max(-1.0, min(1.0, (trace - 1) / 2)))

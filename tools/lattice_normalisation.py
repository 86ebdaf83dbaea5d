#!/usr/bin/env python3
"""The cubic spline's kernel-gradient sums on the lattices the solver starts from, and the long-wave
sound speed they give (docs/studies.md, "The lattice's kernel-gradient sum and the wave speed").

Planar (1D, 2D square, 3D cubic lattice, spacing dp, particle volume dp^D, h = eta dp: what
sph.h_factor gives and the neighbour-count smoothing keeps on an undisturbed lattice):
  S_D(eta) = sum_j dp^D x_ij^2 (-W'(r_ij) / r_ij), the SPH derivative of u = x (exact: 1).
The volume continuity and Eq. 9's force both carry it (sph_rates.cpp; no kernel_correction), so a
long wave runs at S_D c. For a mode u = exp(i k x) the derivative is i G(k) u,
  G(k) = sum_j dp^D sin(k x_ij) (-W'(r_ij) / r_ij) x_ij,
and the phase speed is c G(k) / k (-> S_D c as k -> 0).

Axisymmetric (the ring lattice: rows y = (k + 1/2) dp, ring volume per radian V_j = y_j dp^2, the
mirror ghosts at -y_j; docs/equations.md, "Axisymmetric geometry", integrated density): the
divergence and the pair forces are divided by R_i = sum_j V_j (x_j - x_i) dW/dx_i, which holds the
same lattice sum, so the x derivative's factor is 1 by construction. Printed per row: R_i / y_i,
the continuity's d/dx factor (1 exactly), and the pressure force's factor for p = x,
-sum_j V_j (p_i / R_i + p_j / R_j) dW/dx_i, and the long-wave speed factor along the axis, the
root of their product.

usage: lattice_normalisation.py [ETA ...]   (default 1.2 1.3 1.5 2.0)"""
import math
import sys

import numpy as np

SIGMA = {1: 1.0, 2: 15.0 / (7.0 * math.pi), 3: 3.0 / (2.0 * math.pi)}


def dw_dr(r, h, dim):
    """The cubic spline's dW/dr (sim/include/stresswave/sim/kernel.hpp)."""
    s = r / h
    a, b = np.maximum(2.0 - s, 0.0), np.maximum(1.0 - s, 0.0)
    return SIGMA[dim] / h ** (dim + 1) * (-0.5) * (a * a - 4.0 * b * b)


def offsets(eta, dim):
    """The lattice neighbours (dp = 1) within the support 2 eta, without the particle itself."""
    n = int(math.ceil(2.0 * eta)) + 1
    axes = np.meshgrid(*[np.arange(-n, n + 1)] * dim, indexing="ij")
    x = np.stack([a.ravel() for a in axes], axis=1).astype(float)
    r = np.linalg.norm(x, axis=1)
    keep = (r > 0.0) & (r < 2.0 * eta)
    return x[keep], r[keep]


def planar_sum(eta, dim, k=0.0):
    """S_D(eta) for k = 0, else G(k) / k: the derivative along x of u = x or of exp(i k x)."""
    x, r = offsets(eta, dim)
    weight = -dw_dr(r, eta, dim) / r * x[:, 0]  # -W'/r x_ij, volume 1
    if k == 0.0:
        return float(np.sum(weight * x[:, 0]))
    return float(np.sum(weight * np.sin(k * x[:, 0]))) / k


def ring_rows(eta, rows=8):
    """Per row k (y = k + 1/2, dp = 1): R / y, the continuity's and the force's d/dx factors."""
    n = int(math.ceil(2.0 * eta)) + 1
    ys = np.arange(rows + n + 1) + 0.5
    ys = np.concatenate([ys, -ys])  # the mirror ghosts carry their particle's V and R
    xs = np.arange(-2 * n, 2 * n + 1, dtype=float)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    X, Y = X.ravel(), Y.ravel()
    V = np.abs(Y)

    def sums(xi, yi):
        dx, dy = xi - X, yi - Y
        r = np.hypot(dx, dy)
        inside = (r > 0.0) & (r < 2.0 * eta)
        f = np.zeros_like(r)
        f[inside] = dw_dr(r[inside], eta, 2) / r[inside]
        return dx, f  # dW/dx_i = f dx

    def normaliser(y):
        dx, f = sums(0.0, y)
        return float(np.sum(V * (-dx) * f * dx))  # sum_j V_j (x_j - x_i) dW/dx_i

    R = {abs(y): normaliser(abs(y)) for y in ys}
    out = []
    for k in range(rows):
        y = k + 0.5
        dx, f = sums(0.0, y)
        R_j = np.array([R[abs(yy)] for yy in Y])
        # continuity: D = -(1/R_i) sum_j V_j v_ij dW/dx_i for v = (x, 0), v_ij = dx
        continuity = -np.sum(V * dx * f * dx) / R[y]
        # -rho dv_x/dt for p = x (p_i = 0 at x_i = 0, p_j = -dx): sum_j V_j p_j / R_j dW/dx_i; exact 1
        force = np.sum(V * (-dx) / R_j * f * dx)
        out.append((y, R[y] / y, continuity, force, math.sqrt(continuity * force)))
    return out


def main():
    etas = [float(a) for a in sys.argv[1:]] or [1.2, 1.3, 1.5, 2.0]
    print("planar lattices: S_D = sum_j dp^D x_ij^2 (-W'/r) (the long-wave speed factor), and the phase")
    print("speed factor G(k)/k at wavelengths of 20 and 10 dp")
    print("| h/dp | D | S_D | G/k, 20 dp | G/k, 10 dp |")
    print("|---|---|---|---|---|")
    for eta in etas:
        for dim in (1, 2, 3):
            print(f"| {eta:g} | {dim} | {planar_sum(eta, dim):.4f} | {planar_sum(eta, dim, 2 * math.pi / 20):.4f} "
                  f"| {planar_sum(eta, dim, 2 * math.pi / 10):.4f} |")
    print()
    print("axisymmetric ring lattice (integrated density): per row, R/y, the continuity's and the force's")
    print("d/dx factors, and the long-wave speed factor along the axis")
    print("| h/dp | row y/dp | R/y | continuity | force | speed |")
    print("|---|---|---|---|---|---|")
    for eta in etas:
        for y, r_over_y, cont, force, speed in ring_rows(eta, 4):
            print(f"| {eta:g} | {y:g} | {r_over_y:.4f} | {cont:.4f} | {force:.4f} | {speed:.4f} |")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Reproduces the UR5 link inertia tensors written in models/ur5/ur5.urdf.

Source: K. Kufieta, "Force Estimation in Robotic Manipulators: Modeling,
Simulation and Experiments", master's thesis, NTNU 2014, "Model C"
(github.com/kkufieta/ur5_modeling_force_estimate,
Derive_Dyn_Equations_Model_C/Get_Inertia_Matrices.m). Each link is an assembly
of homogeneous solid cylinders (axis, height h, radius r, mass m, offset d of
the cylinder's centre from the link's centre of mass, all in the link's
standard-DH frame); the link tensor about its centre of mass is the sum of the
cylinders' own tensors and their parallel-axis terms m (|d|^2 I - d d^T).

Run: python3 scripts/kufieta_ur5_inertia.py   (prints the URDF <inertia> attributes)
"""

import numpy as np

MM = 1e-3

# (axis, h [mm], r [mm], m [kg], offset [mm]) per cylinder, per link, as in Kufieta's file.
LINKS = {
    "shoulder_link": [("y", 54.19, 58.9, 3.0, (0, -12.29, 0)), ("y", 75.81, 58.9, 0.7, (0, 52.71, 0))],
    "upper_arm_link": [
        ("z", 54.19, 58.9, 3.0, (-212.5, 0, -16.26)),
        ("z", 75.81, 58.9, 0.7, (-212.5, 0, 48.74)),
        ("x", 307.2, 43.0, 0.993, (0, 0, 21.64)),
        ("z", 54.19, 58.9, 3.0, (212.5, 0, -16.26)),
        ("z", 75.81, 58.9, 0.7, (212.5, 0, 48.74)),
    ],
    "forearm_link": [
        ("z", 48.46, 38.4, 1.0, (-119.93, 0, 19.27)),
        ("z", 56.54, 38.4, 0.219, (-119.93, 0, -33.23)),
        ("x", 294.7, 37.6, 0.686, (65.82, 0, -9)),
        ("z", 52.75, 58.9, 0.1, (272.07, 0, 17.12)),
        ("z", 37.3, 58.9, 0.27, (272.07, 0, -27.9)),
    ],
    "wrist_1_link": [("z", 48.46, 38.4, 1.0, (0, 0, 9.43)), ("z", 56.54, 38.4, 0.219, (0, 0, -43.07))],
    "wrist_2_link": [("z", 48.46, 38.4, 1.0, (0, 0, 9.43)), ("z", 56.54, 38.4, 0.219, (0, 0, -43.07))],
    "wrist_3_link": [("z", 35.0, 38.4, 0.1879, (0, 0, 0))],
}


def cylinder(axis, h, r, m):
    along = 0.5 * m * r * r
    across = m * (3 * r * r + h * h) / 12
    diag = [across] * 3
    diag["xyz".index(axis)] = along
    return np.diag(diag)


def parallel_axis(m, d):
    d = np.asarray(d, dtype=float)
    return m * (d @ d * np.eye(3) - np.outer(d, d))


def main():
    for name, parts in LINKS.items():
        tensor = sum(cylinder(a, h * MM, r * MM, m) + parallel_axis(m, np.array(d) * MM) for a, h, r, m, d in parts)
        mass = sum(p[3] for p in parts)
        ev = np.sort(np.linalg.eigvalsh(tensor))
        assert ev[0] > 0 and ev[0] + ev[1] >= ev[2], name
        attrs = zip(["ixx", "ixy", "ixz", "iyy", "iyz", "izz"], tensor[np.triu_indices(3)])
        print(f"{name} (m = {mass:.4f} kg): " + " ".join(f'{k}="{v:.10g}"' for k, v in attrs))


if __name__ == "__main__":
    main()

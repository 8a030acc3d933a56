"""Boxes of the nine-link 3D walker (Flame) from the body poses in ``lrwalk eval --kinematics``
of a 3D trial: for each body ``<body>_x,_y,_z`` (its centre of mass, m) and ``<body>_qw,_qx,_qy,_qz``
(its orientation, body to world). World frame: x forward, y left, z up.

Each body is a uniform box centred on its centre of mass whose axes are the body axes (ODE's
``dMassSetBoxTotal`` in ``src/model3d/flame.cpp``: in the zero pose every body frame is the world
frame). The sizes and joint offsets below are the defaults of ``configs/models/flame.yaml`` =
``model3d::FlameParams`` (``include/lrwalk/model3d/params.hpp``, docs/MODEL3D.md "Bodies"); a trial
run with another model file draws with these defaults (the kinematics CSV does not carry them)."""

from __future__ import annotations

import numpy as np

#: Bodies in the order of the CSV's pose columns.
BODIES = ("torso", "hiplink_l", "hiplink_r", "thigh_l", "thigh_r", "shank_l", "shank_r",
          "foot_l", "foot_r")

# flame.yaml: torso {length 0.3, depth 0.1, width 0.2, com 0.15}, hip_link {length 0.083, depth
# 0.05, height 0.05}, pelvis_width 0.166, thigh {length 0.3155, depth/width 0.05, com 0.15775},
# shank {length 0.2915, depth/width 0.04, com 0.14575}, foot {length 0.2, width 0.1, thickness
# 0.014, heel_to_ankle 0.05, ankle_height 0.043}
TORSO_LENGTH_M, TORSO_COM_M = 0.3, 0.15
PELVIS_WIDTH_M = 0.166
THIGH_LENGTH_M, THIGH_COM_M = 0.3155, 0.15775
SHANK_LENGTH_M, SHANK_COM_M = 0.2915, 0.14575
FOOT_LENGTH_M, FOOT_WIDTH_M, FOOT_THICKNESS_M = 0.2, 0.1, 0.014
HEEL_TO_ANKLE_M, ANKLE_HEIGHT_M = 0.05, 0.043

#: Box size (x, y, z) of each body in its own frame, m.
BOX_SIZE_M = {
    "torso": (0.1, 0.2, TORSO_LENGTH_M),
    "hiplink_l": (0.05, 0.083, 0.05), "hiplink_r": (0.05, 0.083, 0.05),
    "thigh_l": (0.05, 0.05, THIGH_LENGTH_M), "thigh_r": (0.05, 0.05, THIGH_LENGTH_M),
    "shank_l": (0.04, 0.04, SHANK_LENGTH_M), "shank_r": (0.04, 0.04, SHANK_LENGTH_M),
    "foot_l": (FOOT_LENGTH_M, FOOT_WIDTH_M, FOOT_THICKNESS_M),
    "foot_r": (FOOT_LENGTH_M, FOOT_WIDTH_M, FOOT_THICKNESS_M),
}

# the foot's centre of mass relative to its ankle (flame.cpp foot_com_offset)
_FOOT_COM_FROM_ANKLE = (0.5 * FOOT_LENGTH_M - HEEL_TO_ANKLE_M, 0.0, -ANKLE_HEIGHT_M + 0.5 * FOOT_THICKNESS_M)

#: Named points in body coordinates (relative to the body's centre of mass): the joints, the
#: torso top and the middle of the heel and toe edges of each sole (the contact points).
POINTS_IN_BODY_M: dict[str, tuple[str, tuple[float, ...]]] = {
    "pelvis": ("torso", (0.0, 0.0, -TORSO_COM_M)),
    "torso_top": ("torso", (0.0, 0.0, TORSO_LENGTH_M - TORSO_COM_M)),
}
for _s in ("l", "r"):
    POINTS_IN_BODY_M[f"hip_{_s}"] = (f"thigh_{_s}", (0.0, 0.0, THIGH_COM_M))
    POINTS_IN_BODY_M[f"knee_{_s}"] = (f"thigh_{_s}", (0.0, 0.0, THIGH_COM_M - THIGH_LENGTH_M))
    POINTS_IN_BODY_M[f"knee_{_s}_shank"] = (f"shank_{_s}", (0.0, 0.0, SHANK_COM_M))
    POINTS_IN_BODY_M[f"ankle_{_s}"] = (f"shank_{_s}", (0.0, 0.0, SHANK_COM_M - SHANK_LENGTH_M))
    POINTS_IN_BODY_M[f"ankle_{_s}_foot"] = (f"foot_{_s}", tuple(-c for c in _FOOT_COM_FROM_ANKLE))
    POINTS_IN_BODY_M[f"heel_{_s}"] = (f"foot_{_s}", (-0.5 * FOOT_LENGTH_M, 0.0, -0.5 * FOOT_THICKNESS_M))
    POINTS_IN_BODY_M[f"toe_{_s}"] = (f"foot_{_s}", (0.5 * FOOT_LENGTH_M, 0.0, -0.5 * FOOT_THICKNESS_M))

#: Box corners in units of half the box size, in the order the faces below use.
CORNER_SIGNS = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
#: The six faces of a box as corner indices, counter-clockwise seen from outside.
BOX_FACES = ((0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3))


def is_3d(columns) -> bool:
    """Whether kinematics columns are those of a 3D trial (they carry body poses)."""
    return "torso_qw" in set(columns)


def quaternion_matrix(q) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of unit quaternions (..., 4) in (w, x, y, z) order."""
    q = np.asarray(q, float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def body_poses(kin):
    """Positions (n, 9, 3) and quaternions (n, 9, 4; w, x, y, z) of the BODIES."""
    pos = np.stack([np.stack([np.asarray(kin[f"{b}_{c}"], float) for c in "xyz"], -1) for b in BODIES], -2)
    quat = np.stack([np.stack([np.asarray(kin[f"{b}_q{c}"], float) for c in "wxyz"], -1) for b in BODIES], -2)
    return pos, quat


def box_corners(kin) -> np.ndarray:
    """World corners (n, 9, 8, 3) of every body's box (corner order of CORNER_SIGNS)."""
    pos, quat = body_poses(kin)
    rot = quaternion_matrix(quat)                                          # (n, 9, 3, 3)
    half = 0.5 * np.array([BOX_SIZE_M[b] for b in BODIES])                 # (9, 3)
    local = CORNER_SIGNS[None, :, :] * half[:, None, :]                    # (9, 8, 3)
    return pos[:, :, None, :] + np.einsum("nbij,bkj->nbki", rot, local)


def points(kin) -> dict:
    """World positions {name: (n, 3)} of POINTS_IN_BODY_M (joints from either side of each joint,
    so that a test can check that the poses hold together)."""
    pos, quat = body_poses(kin)
    rot = quaternion_matrix(quat)
    out = {}
    for name, (body, local) in POINTS_IN_BODY_M.items():
        b = BODIES.index(body)
        out[name] = pos[:, b] + rot[:, b] @ np.asarray(local, float)
    return out

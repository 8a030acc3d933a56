"""Boxes of the nine-link 3D walker (Flame) from the body poses in ``lrwalk eval --kinematics``
of a 3D trial: for each body ``<body>_x,_y,_z`` (its centre of mass, m) and ``<body>_qw,_qx,_qy,_qz``
(its orientation, body to world). World frame: x forward, y left, z up.

Each body is a uniform box centred on its centre of mass whose axes are the body axes (ODE's
``dMassSetBoxTotal`` in ``src/model3d/flame.cpp``: in the zero pose every body frame is the world
frame). The sizes and joint offsets come from the model a trial ran with (:meth:`Geometry3d.from_model`,
the ``model:`` section of the resolved trial config K.config.yaml that ``lrwalk eval --kinematics``
writes beside K.csv); the defaults are those of ``configs/models/flame.yaml`` =
``model3d::FlameParams`` (``include/lrwalk/model3d/params.hpp``, docs/MODEL3D.md "Bodies")."""

from __future__ import annotations

import dataclasses

import numpy as np

#: Bodies in the order of the CSV's pose columns.
BODIES = ("torso", "hiplink_l", "hiplink_r", "thigh_l", "thigh_r", "shank_l", "shank_r",
          "foot_l", "foot_r")


@dataclasses.dataclass(frozen=True)
class Geometry3d:
    """What the drawing needs of the Flame model: each body's box and where its joints sit
    (flame.yaml's keys; lengths along the body's z axis, depth along x, width along y)."""
    torso_length_m: float = 0.3
    torso_depth_m: float = 0.1
    torso_width_m: float = 0.2
    torso_com_m: float = 0.15            # above the pelvis centre
    hip_link_length_m: float = 0.083     # along y
    hip_link_depth_m: float = 0.05
    hip_link_height_m: float = 0.05
    pelvis_width_m: float = 0.166        # between the hip joints
    thigh_length_m: float = 0.3155
    thigh_depth_m: float = 0.05
    thigh_width_m: float = 0.05
    thigh_com_m: float = 0.15775         # below the hip joint
    shank_length_m: float = 0.2915
    shank_depth_m: float = 0.04
    shank_width_m: float = 0.04
    shank_com_m: float = 0.14575         # below the knee
    foot_length_m: float = 0.2
    foot_width_m: float = 0.1
    foot_thickness_m: float = 0.014
    heel_to_ankle_m: float = 0.05
    ankle_height_m: float = 0.043

    @classmethod
    def from_model(cls, model: dict | None) -> Geometry3d:
        """The geometry of a resolved 3D ``model:`` section (lrwalk writes every key); keys it
        lacks keep flame.yaml's values."""
        model = model or {}
        values = {}
        for f in dataclasses.fields(cls):
            name = f.name.removesuffix("_m")
            if name == "pelvis_width":
                section, key = model, "pelvis_width"
            elif name in ("heel_to_ankle", "ankle_height"):
                section, key = model.get("foot") or {}, name
            else:
                body = next(b for b in ("hip_link", "torso", "thigh", "shank", "foot") if name.startswith(b + "_"))
                section, key = model.get(body) or {}, name[len(body) + 1:]
            if key in section:
                values[f.name] = float(section[key])
        return cls(**values)

    def box_size_m(self) -> dict[str, tuple[float, float, float]]:
        """Box size (x, y, z) of each body in its own frame, m."""
        hip_link = (self.hip_link_depth_m, self.hip_link_length_m, self.hip_link_height_m)
        thigh = (self.thigh_depth_m, self.thigh_width_m, self.thigh_length_m)
        shank = (self.shank_depth_m, self.shank_width_m, self.shank_length_m)
        foot = (self.foot_length_m, self.foot_width_m, self.foot_thickness_m)
        return {"torso": (self.torso_depth_m, self.torso_width_m, self.torso_length_m),
                "hiplink_l": hip_link, "hiplink_r": hip_link, "thigh_l": thigh, "thigh_r": thigh,
                "shank_l": shank, "shank_r": shank, "foot_l": foot, "foot_r": foot}

    def foot_com_from_ankle_m(self) -> tuple[float, float, float]:
        """The foot's centre of mass relative to its ankle (flame.cpp foot_com_offset)."""
        return (0.5 * self.foot_length_m - self.heel_to_ankle_m, 0.0,
                -self.ankle_height_m + 0.5 * self.foot_thickness_m)

    def points_in_body_m(self) -> dict[str, tuple[str, tuple[float, ...]]]:
        """Named points in body coordinates (relative to the body's centre of mass): the joints,
        the torso top and the middle of the heel and toe edges of each sole (the contact points)."""
        pts: dict[str, tuple[str, tuple[float, ...]]] = {
            "pelvis": ("torso", (0.0, 0.0, -self.torso_com_m)),
            "torso_top": ("torso", (0.0, 0.0, self.torso_length_m - self.torso_com_m)),
        }
        foot_com = self.foot_com_from_ankle_m()
        sole_z = -0.5 * self.foot_thickness_m
        for s in ("l", "r"):
            pts[f"hip_{s}"] = (f"thigh_{s}", (0.0, 0.0, self.thigh_com_m))
            pts[f"knee_{s}"] = (f"thigh_{s}", (0.0, 0.0, self.thigh_com_m - self.thigh_length_m))
            pts[f"knee_{s}_shank"] = (f"shank_{s}", (0.0, 0.0, self.shank_com_m))
            pts[f"ankle_{s}"] = (f"shank_{s}", (0.0, 0.0, self.shank_com_m - self.shank_length_m))
            pts[f"ankle_{s}_foot"] = (f"foot_{s}", tuple(-c for c in foot_com))
            pts[f"heel_{s}"] = (f"foot_{s}", (-0.5 * self.foot_length_m, 0.0, sole_z))
            pts[f"toe_{s}"] = (f"foot_{s}", (0.5 * self.foot_length_m, 0.0, sole_z))
        return pts


#: flame.yaml's geometry, and the sizes and points it gives (drawn when a trial's config is not known).
DEFAULT = Geometry3d()
TORSO_LENGTH_M, TORSO_COM_M = DEFAULT.torso_length_m, DEFAULT.torso_com_m
PELVIS_WIDTH_M = DEFAULT.pelvis_width_m
THIGH_LENGTH_M, THIGH_COM_M = DEFAULT.thigh_length_m, DEFAULT.thigh_com_m
SHANK_LENGTH_M, SHANK_COM_M = DEFAULT.shank_length_m, DEFAULT.shank_com_m
FOOT_LENGTH_M, FOOT_WIDTH_M, FOOT_THICKNESS_M = DEFAULT.foot_length_m, DEFAULT.foot_width_m, DEFAULT.foot_thickness_m
HEEL_TO_ANKLE_M, ANKLE_HEIGHT_M = DEFAULT.heel_to_ankle_m, DEFAULT.ankle_height_m
BOX_SIZE_M = DEFAULT.box_size_m()
POINTS_IN_BODY_M = DEFAULT.points_in_body_m()


def geometry_of(kin, geometry: Geometry3d | None = None) -> Geometry3d:
    """``geometry``, else the one a DataFrame of :func:`.kinematics.load_kinematics3d` carries in
    its ``attrs``, else flame.yaml's."""
    return geometry or getattr(kin, "attrs", {}).get("geometry") or DEFAULT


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


def box_corners(kin, geometry: Geometry3d | None = None) -> np.ndarray:
    """World corners (n, 9, 8, 3) of every body's box (corner order of CORNER_SIGNS), with the
    sizes of :func:`geometry_of`."""
    pos, quat = body_poses(kin)
    rot = quaternion_matrix(quat)                                          # (n, 9, 3, 3)
    sizes = geometry_of(kin, geometry).box_size_m()
    half = 0.5 * np.array([sizes[b] for b in BODIES])                      # (9, 3)
    local = CORNER_SIGNS[None, :, :] * half[:, None, :]                    # (9, 8, 3)
    return pos[:, :, None, :] + np.einsum("nbij,bkj->nbki", rot, local)


def points(kin, geometry: Geometry3d | None = None) -> dict:
    """World positions {name: (n, 3)} of the points of :meth:`Geometry3d.points_in_body_m` (joints
    from either side of each joint, so that a test can check that the poses hold together), with
    the geometry of :func:`geometry_of`."""
    pos, quat = body_poses(kin)
    rot = quaternion_matrix(quat)
    out = {}
    for name, (body, local) in geometry_of(kin, geometry).points_in_body_m().items():
        b = BODIES.index(body)
        out[name] = pos[:, b] + rot[:, b] @ np.asarray(local, float)
    return out

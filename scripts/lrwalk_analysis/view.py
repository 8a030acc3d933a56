"""``scripts/view K.csv --out gait.html [--gif gait.gif]``: watch a trial of ``lrwalk eval
--kinematics K.csv`` (its terrain is read from K.terrain.csv beside it, the walker's segment
lengths and feet from the resolved trial config K.config.yaml) in one self-contained HTML page,
and/or write an animated GIF of it.

3D: a kinematics CSV of a 3D trial (the Flame walker, ``lrwalk eval ... -c configs/trial/paper3d.yaml``;
recognised by its body-pose columns such as torso_qw) gets the 3D page instead: each body drawn as
its box in perspective, the camera following the pelvis from the right rear (drag to orbit, wheel
to zoom), the heightfield K.terrain.csv (x,y,z) near the walker as a shaded mesh, feet coloured
while in contact, and a readout of t, hip x, torso roll/pitch and the stance leg; --gif draws the
same view. Box sizes and joint offsets are those of the trial's model, from K.config.yaml as in 2D
(Flame's defaults, configs/models/flame.yaml, without one)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .kinematics import (
    config_path_for,
    kinematics_is_3d,
    load_heightfield,
    load_kinematics,
    load_kinematics3d,
    load_terrain,
    terrain_path_for,
)


def parse_args(argv):
    p = argparse.ArgumentParser(prog="scripts/view", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("kinematics", type=Path, metavar="K.csv", help="kinematics CSV of lrwalk eval --kinematics")
    p.add_argument("--out", type=Path, help="HTML page to write (default: K.html unless --gif is given)")
    p.add_argument("--gif", type=Path, help="animated GIF to write")
    p.add_argument("--terrain", type=Path, help="terrain CSV (default: K.terrain.csv; x,y,z for a 3D trial)")
    p.add_argument("--config", type=Path,
                   help="resolved trial config whose model geometry is drawn (default: K.config.yaml)")
    p.add_argument("--rate", type=float, default=100.0, help="frames per simulated second in the page (default 100)")
    p.add_argument("--gif-fps", type=int, default=25, help="GIF frames per second (default 25)")
    p.add_argument("--gif-playback", type=float, default=1.0,
                   help="simulated seconds per real second in the GIF (default 1; 0.5 = slow motion)")
    p.add_argument("--gif-seconds", type=float, help="only the first N simulated seconds in the GIF")
    p.add_argument("--title", help="page title (default: the file name)")
    return p.parse_args(argv)


def main(argv=None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        three_d = kinematics_is_3d(args.kinematics)
        load = load_kinematics3d if three_d else load_kinematics
        kin = load(args.kinematics, args.config)
        terrain_file = args.terrain or terrain_path_for(args.kinematics)
        terrain = (load_heightfield if three_d else load_terrain)(terrain_file)
    except (OSError, ValueError) as e:
        print(f"scripts/view: {e}", file=sys.stderr)
        return 2
    if "geometry" not in kin.attrs:
        default = "flame.yaml's body sizes" if three_d else "Table 1's segment geometry"
        print(f"scripts/view: no trial config at {config_path_for(args.kinematics)}: drawing {default}",
              file=sys.stderr)
    if terrain is None:
        print(f"scripts/view: no terrain at {terrain_file}: drawing the walker without it", file=sys.stderr)
    # the 3D page and GIF for a 3D trial, else the 2D ones (imported only when written)
    tag, kind = (" (3D)", "lrwalk 3D") if three_d else ("", "lrwalk")
    out = args.out if args.out or args.gif else args.kinematics.with_suffix(".html")
    if out:
        if three_d:
            from .viewer3d import write_html3d as write_page
        else:
            from .viewer import write_html as write_page  # type: ignore[assignment]
        write_page(kin, terrain, out, title=args.title or f"{kind}: {args.kinematics.name}", rate_hz=args.rate)
        print(f"scripts/view: wrote {out}{tag}")
    if args.gif:
        if three_d:
            from .animation3d import write_gif3d as write_anim
        else:
            from .animation import write_gif as write_anim  # type: ignore[assignment]
        write_anim(kin, terrain, args.gif, fps=args.gif_fps, playback=args.gif_playback,
                  max_seconds=args.gif_seconds)
        print(f"scripts/view: wrote {args.gif}{tag}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

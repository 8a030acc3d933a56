"""Colours and figure output shared by the report's figures, the GIF and the HTML viewer."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

WALKER = "#e4572e"        # upper body and hip: the walker colour the browser test looks for
LEFT_LEG = "#1d3557"
RIGHT_LEG = "#7fa7d4"
CONTACT = "#2a9d3a"
STANCE = "#f2b705"
TERRAIN_EDGE = "#6b5a43"
TERRAIN_FILL = "#d8ccb4"
BACKGROUND = "#f7f5f0"

plt.rcParams.update({
    "figure.dpi": 100, "savefig.dpi": 150, "font.size": 9, "axes.titlesize": 10,
    "axes.spines.top": False, "axes.spines.right": False,
    "svg.hashsalt": "lrwalk",  # stable SVG ids: the same inputs give the same file
    "svg.fonttype": "none",
})


def save(fig, out_dir, stem) -> list[Path]:
    """Writes ``stem.png`` and ``stem.svg`` in out_dir and closes the figure."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for ext in ("png", "svg"):
        p = out_dir / f"{stem}.{ext}"
        fig.savefig(p, bbox_inches="tight", metadata={"Date": None} if ext == "svg" else None)
        paths.append(p)
    plt.close(fig)
    return paths

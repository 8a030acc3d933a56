"""Table 3 as a picture: survival frequency of every connection, ours beside the paper's."""

from __future__ import annotations

from .layout import INPUTS, NETWORKS, is_fixed
from .style import plt, save
from .tables import Table3

SHORT = {"upper_body": "1 upper\nbody", "inter_leg": "2 inter-\nleg", "stance_knee": "3 stance\nknee",
         "swing_knee": "4 swing\nknee", "stance_ankle": "5 stance\nankle", "swing_ankle": "6 swing\nankle"}


def plot_survival(t3: Table3, out_dir, stem="table3_survival"):
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 5.6), sharey=True)
    for ax, data, title in ((axes[0], t3.frequency, f"ours ({len(t3.runs)} pruned run"
                             f"{'s' if len(t3.runs) != 1 else ''})"),
                            (axes[1], t3.paper, "paper (50 runs)")):
        im = ax.imshow(data, cmap="viridis", vmin=0, vmax=1, aspect="auto")
        for i, inp in enumerate(INPUTS):
            for j, net in enumerate(NETWORKS):
                v = data[i, j]
                ax.text(j, i, f"{v:.2f}", ha="center", va="center", fontsize=6.5,
                        color="black" if v > 0.6 else "white",
                        fontweight="bold" if is_fixed(net, inp) else "normal")
        ax.set_xticks(range(len(NETWORKS)), [SHORT[n] for n in NETWORKS], fontsize=7)
        ax.set_yticks(range(len(INPUTS)), INPUTS, fontsize=7)
        ax.set_title(title)
        for side in ("left", "bottom"):
            ax.spines[side].set_visible(False)
    fig.colorbar(im, ax=axes, shrink=0.7, label="share of runs keeping the connection")
    fig.suptitle("Table 3: connections surviving pruning (bold: local or bias, never pruned)",
                 fontsize=10)
    return save(fig, out_dir, stem)

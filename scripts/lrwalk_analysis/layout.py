"""The controller layout as the paper's Table 3 lists it (docs/CONTROL.md), and which framework
(LPD, FIL, SIL, RSIL: Section 2.5) a stage of ``lrwalk evolve`` stands for."""

#: The six networks, in the order of genotype files, pruning masks and Table 3's columns.
NETWORKS = ("upper_body", "inter_leg", "stance_knee", "swing_knee", "stance_ankle", "swing_ankle")

#: The sixteen inputs of every network, in mask-bit order (Table 3's rows).
INPUTS = ("phi_b", "phi_t_st", "phi_il", "phi_k_st", "phi_k_sw", "phi_a_st", "phi_a_sw",
          "dphi_b", "dphi_t_st", "dphi_il", "dphi_k_st", "dphi_k_sw", "dphi_a_st", "dphi_a_sw",
          "DS", "bias")

#: Each network's local angle and local rate: with the bias, the connections pruning never removes.
LOCAL_INPUTS = {
    "upper_body": ("phi_b", "dphi_b"),
    "inter_leg": ("phi_il", "dphi_il"),
    "stance_knee": ("phi_k_st", "dphi_k_st"),
    "swing_knee": ("phi_k_sw", "dphi_k_sw"),
    "stance_ankle": ("phi_a_st", "dphi_a_st"),
    "swing_ankle": ("phi_a_sw", "dphi_a_sw"),
}

#: Human-readable network names (Table 3's column heads).
NETWORK_TITLES = {
    "upper_body": "Net 1 (upper body)", "inter_leg": "Net 2 (inter-leg)",
    "stance_knee": "Net 3 (stance knee)", "swing_knee": "Net 4 (swing knee)",
    "stance_ankle": "Net 5 (stance ankle)", "swing_ankle": "Net 6 (swing ankle)",
}

#: Stage name -> framework. SIL is the winner of post-pruning optimisation (Section 2.7.5).
FRAMEWORK_OF_STAGE = {"lpd": "LPD", "fil": "FIL", "post_prune": "SIL", "rsil": "RSIL"}

#: Frameworks in the order of Tables 4 and 5.
FRAMEWORKS = ("LPD", "FIL", "SIL", "RSIL")


def is_fixed(network: str, inp: str) -> bool:
    """True for a connection that pruning cannot remove (local angle, local rate, bias)."""
    return inp == "bias" or inp in LOCAL_INPUTS[network]


def framework_of(stage_name: str):
    """The framework a stage stands for, or None (e.g. ``prune``, or a stage of another name)."""
    return FRAMEWORK_OF_STAGE.get(stage_name)


def parse_mask(text: str):
    """A pruning.csv ``elite_mask`` (six groups of sixteen 0/1 characters separated by '|', first
    character = first input) as {network: set of connected inputs}."""
    groups = text.strip().split("|")
    if len(groups) != len(NETWORKS) or any(len(g) != len(INPUTS) for g in groups):
        raise ValueError(f"elite_mask: expected 6 groups of 16 bits separated by '|', got {text!r}")
    return {net: {inp for inp, bit in zip(INPUTS, g) if bit == "1"}
            for net, g in zip(NETWORKS, groups)}

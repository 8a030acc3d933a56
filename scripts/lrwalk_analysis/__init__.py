"""lrwalk_analysis: the paper's 2D figures and tables from lrwalk run directories, and a gait viewer.

Entry points: ``scripts/report`` (:mod:`lrwalk_analysis.report`) and ``scripts/view``
(:mod:`lrwalk_analysis.view`). The modules follow the concepts they implement:

- :mod:`.layout`      networks, inputs, local connections, stage -> framework (docs/CONTROL.md)
- :mod:`.rundir`      reading one ``lrwalk evolve`` run directory (docs/EVOLUTION.md)
- :mod:`.paper`       the paper's figures and tables (docs/paper-results.yaml)
- :mod:`.kinematics`  reading ``lrwalk eval --kinematics`` output and running ``lrwalk eval``
- :mod:`.geometry`    stick-figure points from the generalised coordinates (docs/MODEL2D.md)
- :mod:`.strides`     heel strikes, strides and role-based sensor angles (Figure 6, Table 5)
- :mod:`.fitness_figure`, :mod:`.filmstrip_figure`, :mod:`.density_figure`,
  :mod:`.survival_figure`, :mod:`.tables`   Figures 4-6 and Tables 3-5
- :mod:`.viewer`, :mod:`.animation`   the self-contained HTML viewer and the animated GIF
- :mod:`.style`       colours and PNG + SVG output shared by all of them
"""

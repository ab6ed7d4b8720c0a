"""Tools that read infosched's outputs, in plain Python (numpy, PyYAML):

- studies, pages, tables: the study registry (scripts/studies.yaml), its
  driver and the pages of docs/data it writes (scripts/study.py);
- compare: two builds, or two option sets, on the same seeds
  (scripts/compare.py);
- diagnostics, each run as `python3 -m infosched_tools.NAME` (usage in its docstring):
  trace_realisation, associations, first_tracked, nees_by_range,
  reference_particle_filter, close_range_update;
- weaving_path: writes a weaving target's trajectory file;
- team_configs: writes configs/scale/team_mNN.yaml.

Put the folder python/ of the source tree on PYTHONPATH (scripts/ does).
"""

controller:
  type: stismc
  variant: paper_like
  vf_dot_mode: omit

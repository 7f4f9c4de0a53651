# extends a file that itself extends base.yaml; lists are replaced whole.
extends: sub/derived_list.yaml
flight:
  mode: hover

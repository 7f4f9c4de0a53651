rotor:
  stations: [0 m, 1 ft, 2 in, 3]
  tags: [a, b]
  mode: hovr
  enabled: yes

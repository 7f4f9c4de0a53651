airfoils:
  - radius: 1 m
  - 3
  - airfoils: [{file: /etc/hostname}]

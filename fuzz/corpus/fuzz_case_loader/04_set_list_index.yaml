--set rotor.airfoils.1.file=x
rotor:
  airfoils:
    - file: a
      solidity: 50 %

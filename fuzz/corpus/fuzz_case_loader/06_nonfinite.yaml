rotor:
  radius: .nan
  speed: -.inf
  omega: 1e999 rpm

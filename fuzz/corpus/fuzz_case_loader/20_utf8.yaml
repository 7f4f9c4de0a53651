rotor:
  radius: "8 °"
  twist: 8°

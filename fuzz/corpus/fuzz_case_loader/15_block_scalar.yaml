flight:
  speed: "150 kt"
  name: |
    multi
    line
  temperature: 15 degC

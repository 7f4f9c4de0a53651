rotor: 1
---
flight: 2

%YAML:1.0
---
# Thesis 3.3.3 scenario 3: "pour the sauce into the bowl" (data/sec/scenario3_pour.yml, same object order): the
# red apple lies in the bowl, the sauce is hidden in the bottle (absent, A) until it is poured. Colours are BGR.
name: scenario3
goal: "pour bottle bowl"
symbolic: false
objects:
  - { name: bowl, shape: cylinder, size: [0.08, 0, 0.025], x: 0.05, y: 0.0, colour: [190, 90, 160], properties: [container] }
  - { name: red_apple, shape: sphere, size: [0.03, 0, 0], x: 0.09, y: 0.0, on: bowl, colour: [40, 40, 200] }
  - { name: bottle, shape: cylinder, size: [0.03, 0, 0.08], x: -0.17, y: 0.06, colour: [160, 160, 40], properties: [container] }
  - { name: sauce, shape: cylinder, size: [0.035, 0, 0.01], x: 0.05, y: 0.0, hidden: true, colour: [20, 90, 140], properties: [liquid] }

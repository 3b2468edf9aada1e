<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed protocol's environments and robot with the frontier strategy beside the four thesis
     strategies (docs/strategies.md, "Frontier against the thesis strategies"): 20 tests of
     120 s per pair, base seed 1. Run it with scout batch and a results database (docs/evaluation.md). -->
<suite name="frontier">
  <base file="example.xml"/>
  <tests>20</tests>
  <runtime>120</runtime>
  <seed>1</seed>
  <environments>
    <environment file="environments/seed-one.xml"/>
    <environment file="environments/seed-two.xml"/>
    <environment file="environments/seed-three.xml"/>
  </environments>
  <strategies>
    <strategy>wall-following</strategy>
    <strategy>random-avoidance</strategy>
    <strategy>direct-quadrants</strategy>
    <strategy>implied-quadrants</strategy>
    <strategy>frontier</strategy>
  </strategies>
</suite>

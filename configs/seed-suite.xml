<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed's evaluation protocol (thesis chapter 5): the four strategies in the three test
     environments, 100 tests of 120 s per pair, base seed 1. Robot and behaviour come from the
     seed's config, configs/example.xml (its own environment and strategy are not used).
     Run it with scout batch configs/seed-suite.xml and a results database (docs/evaluation.md). -->
<suite name="seed">
  <base file="example.xml"/>
  <tests>100</tests>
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
  </strategies>
</suite>

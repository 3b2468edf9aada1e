<?xml version="1.0" encoding="UTF-8"?>
<!-- Worlds frontier was not developed on: three of rooms and corridors and three of clutter,
     written by scripts/generate_world.py (its option all writes this set; the parameters are in
     the script's header, fixed before any strategy ran in them), with the seed's robot and behaviour
     and the frontier suite's strategies: 20 tests of 120 s per pair, base seed 1 (docs/strategies.md,
     "Frontier against the thesis strategies"). Each world has its own start. -->
<suite name="generated">
  <base file="example.xml"/>
  <tests>20</tests>
  <runtime>120</runtime>
  <seed>1</seed>
  <environments>
    <environment file="environments/generated/rooms-1.xml"/>
    <environment file="environments/generated/rooms-2.xml"/>
    <environment file="environments/generated/rooms-3.xml"/>
    <environment file="environments/generated/clutter-1.xml"/>
    <environment file="environments/generated/clutter-2.xml"/>
    <environment file="environments/generated/clutter-3.xml"/>
  </environments>
  <strategies>
    <strategy>wall-following</strategy>
    <strategy>random-avoidance</strategy>
    <strategy>direct-quadrants</strategy>
    <strategy>implied-quadrants</strategy>
    <strategy>frontier</strategy>
  </strategies>
</suite>

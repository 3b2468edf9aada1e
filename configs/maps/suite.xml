<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis strategies and frontier in the two bundled real maps, each in its own frame with its own
     start pose: scout batch configs/maps/suite.xml DB (docs/evaluation.md). The robot and
     behaviour come from office.xml. -->
<suite name="maps">
  <base file="office.xml"/>
  <tests>10</tests>
  <runtime>120</runtime>
  <environments>
    <environment file="office-beacons.xml"/>
    <environment file="tb3_sandbox.yaml" start="-2 -0.5 0"/>
  </environments>
  <strategies>
    <strategy>wall-following</strategy>
    <strategy>random-avoidance</strategy>
    <strategy>direct-quadrants</strategy>
    <strategy>implied-quadrants</strategy>
    <strategy>frontier</strategy>
  </strategies>
</suite>

<?xml version="1.0" encoding="UTF-8"?>
<!-- A small sweep (docs/evaluation.md, "Sweeps"): the seed protocol's environments and strategies
     at three odometry noises. Each noise is a variant; all variants use the same test seeds. -->
<suite name="sweep">
  <base file="example.xml"/>
  <tests>5</tests>
  <runtime>60</runtime>
  <seed>1</seed>
  <environments>
    <environment file="environments/seed-one.xml"/>
    <environment file="environments/seed-two.xml"/>
  </environments>
  <strategies>
    <strategy>wall-following</strategy>
    <strategy>random-avoidance</strategy>
  </strategies>
  <sweep name="robot.noise" values="0.0005 0.005 0.05"/>
</suite>

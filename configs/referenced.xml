<?xml version="1.0" encoding="UTF-8"?>
<!-- The environment comes from its own file, found relative to this one (docs/config.md). -->
<root>
  <tests>3</tests>
  <seed>7</seed>
  <environment file="environments/open.xml"/>
  <robot width="2" height="1.5">
    <start><vertex x="10" y="10" angle="45"/></start>
    <moveRate>2</moveRate>
    <turnRate>90</turnRate>
    <lidarRate>360</lidarRate>
    <noise>0.05</noise>
    <turnNoise>0.02</turnNoise>
    <detector maxRange="30"/>
  </robot>
  <behaviour>
    <grid><startGran>2</startGran><minGran>0.5</minGran><split>0.5</split></grid>
    <strategy>random-walk</strategy>
    <param name="minTurn" value="120"/>
  </behaviour>
  <display width="640" height="640">
    <default><robotV/><obstaclesV/><beaconsV/><pathV/></default>
    <runtime>60</runtime>
  </display>
</root>

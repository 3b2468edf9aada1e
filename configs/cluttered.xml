<?xml version="1.0" encoding="UTF-8"?>
<!-- Long random walks through configs/environments/cluttered.xml (property tests). -->
<root>
  <tests>10</tests>
  <environment file="environments/cluttered.xml"/>
  <robot width="2" height="1.5">
    <start><vertex x="3" y="24"/></start>
    <moveRate>2</moveRate>
    <turnRate>90</turnRate>
    <lidarRate>360</lidarRate>
    <noise>0.05</noise>
  </robot>
  <behaviour>
    <grid><startGran>2</startGran><minGran>0.5</minGran><split>0.5</split></grid>
    <strategy>random-walk</strategy>
  </behaviour>
  <display width="800" height="800">
    <default><robotV/><lidarV/><obstaclesV/><beaconsV/><pathV/></default>
    <runtime>600</runtime>
  </display>
</root>

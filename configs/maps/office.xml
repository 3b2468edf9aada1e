<?xml version="1.0" encoding="UTF-8"?>
<!-- A generated office floor, 30 m x 20 m with rooms off a corridor and two beacons
     (office-beacons.xml); the start pose comes from the environment. -->
<root>
  <tests>3</tests>
  <environment file="office-beacons.xml"/>
  <robot width="0.3" height="0.3">
    <moveRate>0.3</moveRate>
    <turnRate>90</turnRate>
    <lidarRate>360</lidarRate>
    <noise>0.01</noise>
    <detector maxRange="3.5"/>
  </robot>
  <behaviour>
    <grid><startGran>0.4</startGran><minGran>0.1</minGran><split>0.5</split></grid>
    <strategy>random-walk</strategy>
  </behaviour>
  <display width="900" height="600">
    <default><robotV/><lidarV/><obstaclesV/><beaconsV/><pathV/><gridV/></default>
    <runtime>120</runtime>
  </display>
</root>

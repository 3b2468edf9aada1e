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
    <lidar beams="180" fov="360" rate="10" maxRange="3.5" rangeNoise="0.0001"/>
  </robot>
  <behaviour>
    <grid><startGran>0.4</startGran><minGran>0.1</minGran><split>0.5</split></grid>
    <occupancy cell="0.05"/>
    <strategy>random-walk</strategy>
  </behaviour>
  <display width="900" height="600">
    <default><robotV/><lidarV/><obstaclesV/><beaconsV/><pathV/><occupancyV/></default>
    <runtime>120</runtime>
  </display>
</root>

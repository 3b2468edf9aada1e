<?xml version="1.0" encoding="UTF-8"?>
<!-- The TurtleBot3 sandbox map (ROS map_server format, nav2_bringup, Apache-2.0; NOTICE.md) in
     its own frame: the robot starts at (-2, -0.5), a pose read off RViz, with a TurtleBot-sized
     footprint and a 3.5 m LDS-style range finder. Unknown pixels count as obstacles, so the
     robot explores the mapped area. docs/config.md, "Map environments". -->
<root>
  <tests>3</tests>
  <environment file="tb3_sandbox.yaml"/>
  <robot width="0.2" height="0.2">
    <start><vertex x="-2" y="-0.5" angle="0"/></start>
    <moveRate>0.2</moveRate>
    <turnRate>90</turnRate>
    <lidarRate>360</lidarRate>
    <noise>0.01</noise>
    <detector maxRange="3.5"/>
  </robot>
  <behaviour>
    <grid><startGran>0.4</startGran><minGran>0.1</minGran><split>0.5</split></grid>
    <strategy>random-walk</strategy>
  </behaviour>
  <display width="800" height="800">
    <default><robotV/><lidarV/><obstaclesV/><beaconsV/><pathV/><gridV/></default>
    <runtime>120</runtime>
  </display>
</root>

<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE root [
<!ELEMENT root (tests, seed?, stepRate?, stuckDistance?, stuckTime?, truthCell?,
  mapThreshold?, environment, robot, behaviour, display, results?)>
<!ELEMENT tests (#PCDATA)>
<!ELEMENT seed (#PCDATA)>
<!ELEMENT stepRate (#PCDATA)>
<!ELEMENT stuckDistance (#PCDATA)>
<!ELEMENT stuckTime (#PCDATA)>
<!ELEMENT truthCell (#PCDATA)>
<!ELEMENT mapThreshold (#PCDATA)>
<!ELEMENT results (#PCDATA)>
<!ELEMENT environment (start?, polygon*)>
<!ATTLIST environment
  width CDATA #IMPLIED
  height CDATA #IMPLIED
  file CDATA #IMPLIED
  name CDATA #IMPLIED
  unknown (obstacle|free) #IMPLIED
  start CDATA #IMPLIED>
<!ELEMENT polygon (vertex+)>
<!ATTLIST polygon beacon (true|false) "false">
<!ELEMENT vertex EMPTY>
<!ATTLIST vertex
  x CDATA #REQUIRED
  y CDATA #REQUIRED
  angle CDATA #IMPLIED>
<!ELEMENT robot (start?, moveRate, turnRate, lidarRate, noise, turnNoise?, detector?, lidar?)>
<!ATTLIST robot
  width CDATA #REQUIRED
  height CDATA #REQUIRED>
<!ELEMENT start (vertex)>
<!ELEMENT moveRate (#PCDATA)>
<!ELEMENT turnRate (#PCDATA)>
<!ELEMENT lidarRate (#PCDATA)>
<!ELEMENT noise (#PCDATA)>
<!ELEMENT turnNoise (#PCDATA)>
<!ELEMENT detector EMPTY>
<!ATTLIST detector
  maxRange CDATA #IMPLIED
  rangeNoise CDATA #IMPLIED>
<!ELEMENT lidar EMPTY>
<!ATTLIST lidar
  beams CDATA #REQUIRED
  fov CDATA #IMPLIED
  rate CDATA #IMPLIED
  maxRange CDATA #IMPLIED
  rangeNoise CDATA #IMPLIED>
<!ELEMENT behaviour (grid, occupancy?, collisionThreshold?, strategy, param*)>
<!ELEMENT occupancy EMPTY>
<!ATTLIST occupancy cell CDATA #IMPLIED>
<!ELEMENT grid (startGran, minGran, split)>
<!ELEMENT startGran (#PCDATA)>
<!ELEMENT minGran (#PCDATA)>
<!ELEMENT split (#PCDATA)>
<!ELEMENT collisionThreshold (#PCDATA)>
<!ELEMENT strategy (#PCDATA)>
<!ELEMENT param EMPTY>
<!ATTLIST param
  name CDATA #REQUIRED
  value CDATA #REQUIRED>
<!ELEMENT display (default, runtime)>
<!ATTLIST display
  width CDATA #REQUIRED
  height CDATA #REQUIRED>
<!ELEMENT default (robotV?, lidarV?, obstaclesV?, beaconsV?, overlayV?, collisionV?,
  detectorV?, ellipsesV?, pathV?, gridV?, occupancyV?, mappingsV?, verticesV?, trackerV?,
  quadrantsV?, seekV?, frontiersV?, frontierPlanV?, debugV?)>
<!ELEMENT robotV EMPTY>
<!ELEMENT lidarV EMPTY>
<!ELEMENT obstaclesV EMPTY>
<!ELEMENT beaconsV EMPTY>
<!ELEMENT overlayV EMPTY>
<!ELEMENT collisionV EMPTY>
<!ELEMENT detectorV EMPTY>
<!ELEMENT ellipsesV EMPTY>
<!ELEMENT pathV EMPTY>
<!ELEMENT gridV EMPTY>
<!ELEMENT occupancyV EMPTY>
<!ELEMENT mappingsV EMPTY>
<!ELEMENT verticesV EMPTY>
<!ELEMENT trackerV EMPTY>
<!ELEMENT quadrantsV EMPTY>
<!ELEMENT seekV EMPTY>
<!ELEMENT frontiersV EMPTY>
<!ELEMENT frontierPlanV EMPTY>
<!ELEMENT debugV EMPTY>
<!ELEMENT runtime (#PCDATA)>
]>
<!-- Scout's quick-start config: a 50 x 50 world with a central beacon and a few obstacles.
     Lengths are environment units, times seconds, angles degrees (docs/config.md). -->
<root>
  <tests>1</tests>
  <environment width="50" height="50">
    <!-- The beacon: the robot localises itself whenever its beam hits this square. -->
    <polygon beacon="true">
      <vertex x="23" y="23"/><vertex x="27" y="23"/><vertex x="27" y="27"/><vertex x="23" y="27"/>
    </polygon>
    <polygon>
      <vertex x="8" y="30"/><vertex x="16" y="30"/><vertex x="16" y="34"/><vertex x="8" y="34"/>
    </polygon>
    <polygon>
      <vertex x="35" y="8"/><vertex x="44" y="8"/><vertex x="40" y="16"/>
    </polygon>
    <polygon>
      <vertex x="32" y="34"/><vertex x="42" y="34"/><vertex x="42" y="44"/><vertex x="39" y="44"/>
      <vertex x="39" y="37"/><vertex x="32" y="37"/>
    </polygon>
    <polygon>
      <vertex x="10" y="12"/><vertex x="11" y="12"/><vertex x="11" y="22"/><vertex x="10" y="22"/>
    </polygon>
  </environment>
  <robot width="2" height="1.5">
    <start><vertex x="5" y="5" angle="0"/></start>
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
    <default><robotV/><lidarV/><obstaclesV/><beaconsV/><pathV/><gridV/></default>
    <runtime>120</runtime>
  </display>
</root>

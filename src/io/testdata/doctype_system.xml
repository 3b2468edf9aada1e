<?xml version="1.0" encoding="UTF-8"?>
<!-- A DOCTYPE naming a remote DTD: Scout must neither fetch it nor fail for it. -->
<!DOCTYPE root PUBLIC "-//Scout//Unreachable//EN" "http://scout.invalid/config.dtd">
<root>
  <tests>100</tests>
  <environment width="50" height="50">
    <polygon beacon="true">
      <vertex x="23" y="23"/><vertex x="27" y="23"/><vertex x="27" y="27"/><vertex x="23" y="27"/>
    </polygon>
  </environment>
  <robot width="2" height="1.5">
    <start><vertex x="5" y="5"/></start>
    <moveRate>2</moveRate><turnRate>90</turnRate><lidarRate>360</lidarRate><noise>0.05</noise>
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

<!DOCTYPE root [
<ELEMENT root (tests , environment , robot , behaviour , display)>
<ELEMENT tests (#PCDATA)>
<ELEMENT environment (polygon*)>
<ELEMENT polygon (vertex+)>
<ELEMENT vertex EMPTY>
<ELEMENT robot (start , moveRate , turnRate , lidarRate , noise)>
<ELEMENT start (vertex)>
<ELEMENT moveRate (#PCDATA)>
<ELEMENT turnRate (#PCDATA)>
<ELEMENT lidarRate (#PCDATA)>
<ELEMENT noise (#PCDATA)>
<ELEMENT behaviour (grid , strategy)>
<ELEMENT grid (startGran , minGran , split)>
<ELEMENT startGran (#PCDATA)>
<ELEMENT minGran (#PCDATA)>
<ELEMENT split (#PCDATA)>
<ELEMENT strategy (#PCDATA)>
<ELEMENT display (default , runtime)>
<ELEMENT default (robotV? , lidarV? , obstaclesV? , beaconsV? , overlayV? ,
    collisionV? , detectorV? , ellipsesV? , pathV? , gridV? , mappingsV? ,
    verticesV? , trackerV? , debugV?)>
<ELEMENT robotV EMPTY>
<ELEMENT lidarV EMPTY>
<ELEMENT obstaclesV EMPTY>
<ELEMENT beaconsV EMPTY>
<ELEMENT overlayV EMPTY>
<ELEMENT collisionV EMPTY>
<ELEMENT detectorV EMPTY>
<ELEMENT ellipsesV EMPTY>
<ELEMENT pathV EMPTY>
<ELEMENT gridV EMPTY>
<ELEMENT mappingsV EMPTY>
<ELEMENT verticesV EMPTY>
<ELEMENT trackerV EMPTY>
<ELEMENT quadrantsV EMPTY>
<ELEMENT seekV EMPTY>
<ELEMENT debugV EMPTY>
<ELEMENT runtime (#PCDATA)>

<!--!ATTLIST environment width CDATA #REQUIRED-->
<!--!ATTLIST environment height CDATA #REQUIRED-->
<!--!ATTLIST polygon beacon (true|false) 'false'-->
<!--!ATTLIST vertex x CDATA #REQUIRED-->
<!--!ATTLIST vertex y CDATA #REQUIRED-->
<!--!ATTLIST robot width CDATA #REQUIRED-->
<!--!ATTLIST robot height CDATA #REQUIRED-->
<!--!ATTLIST display width CDATA #REQUIRED-->
<!--!ATTLIST display height CDATA #REQUIRED-->
]>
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

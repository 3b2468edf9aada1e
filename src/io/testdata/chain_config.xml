<root>
  <tests>100</tests>
  <environment file="env_chain_1.xml"/>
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

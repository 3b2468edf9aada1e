<?xml version="1.0" encoding="UTF-8"?>
<!-- The generated office floor (make_office.py) with two beacons added in the map's frame, and
     its own start pose in the corridor. docs/config.md, "Map environments". -->
<environment file="office.yaml" name="office" start="-12 0 0">
  <polygon beacon="true">
    <vertex x="-13.7" y="-7.2"/><vertex x="-13.3" y="-7.2"/>
    <vertex x="-13.3" y="-6.8"/><vertex x="-13.7" y="-6.8"/>
  </polygon>
  <polygon beacon="true">
    <vertex x="10.3" y="5.8"/><vertex x="10.7" y="5.8"/>
    <vertex x="10.7" y="6.2"/><vertex x="10.3" y="6.2"/>
  </polygon>
</environment>

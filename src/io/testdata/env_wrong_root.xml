<?xml version="1.0"?>
<root>
  <tests>1</tests>
</root>

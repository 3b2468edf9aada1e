<?xml version="1.0"?>
<!DOCTYPE root [
  <!ELEMENT root ANY>
  <!ENTITY xxe SYSTEM "file:///etc/passwd">
]>
<root>
  <tests>&xxe;</tests>
</root>

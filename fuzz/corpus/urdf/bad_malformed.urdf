<?xml version="1.0"?>
<!-- Bad input: the XML is cut off (no closing tags). -->
<robot name="bad">
  <link name="base">
    <inertial><mass value="1"/>

<?xml version="1.0"?>
<robot name="bad">
  <link name="base"/>
  <link name="l1"><inertial><origin xyz="0.1 0 0"/><mass 
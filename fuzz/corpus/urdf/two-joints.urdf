<?xml version="1.0"?>
<robot name="short">
  <link name="a"><collision><geometry><cylinder radius="0.1" length="0.2"/></geometry></collision></link>
  <link name="b"><collision><origin xyz="0 0 0.1" rpy="0 0.5 0"/><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="j2" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0.1 0 0" rpy="0.1 0.2 0.3"/></joint>
</robot>

<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="seed">
  <xacro:arg name="n" default="2"/>
  <xacro:property name="r" value="${0.1 * $(arg n)}"/>
  <xacro:property name="blk"><origin xyz="0 0 ${r}"/></xacro:property>
  <xacro:macro name="m" params="p q:=^|1 *b **c">
    <link name="${p}_${q}"><xacro:insert_block name="b"/><xacro:insert_block name="c"/></link>
  </xacro:macro>
  <xacro:m p="a"><origin rpy="${pi/2} 0 ${radians(30)}"/><c><xacro:insert_block name="blk"/></c></xacro:m>
  <xacro:if value="${r > 0.1 and not False}"><link name="x"/></xacro:if>
  <xacro:unless value="$(arg arm)"><link name="y"/></xacro:unless>
  <xacro:include filename="$(find hemuro_sensors)/urdf/lidar.xacro" ns="s"/>
  <xacro:s.lidar parent="a_1"><origin xyz="${s.radius} 0 0"/></xacro:s.lidar>
</robot>

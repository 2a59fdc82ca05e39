<!-- The arm (issue #14): arm_node (perceive -> SEC -> plan -> primitives -> monitor) and, unless sim:=false, the
     simulated tabletop arm_sim_node that renders the RGB-D stream and executes the commands; both in one namespace.
     Publish a goal: rostopic pub -1 /arm/goal std_msgs/String "pick_and_place cutting_board plate" -->
<launch>
  <arg name="scenario" default="2" doc="thesis 3.3.3 scenario 1..4 (0: use scene)"/>
  <arg name="scene" default="" doc="a world file (apps/arm/README.md) instead of a scenario (set scenario:=0)"/>
  <arg name="input" default="cloud" doc="arm_node input: cloud (PointCloud2) or images (depth + colour + camera info)"/>
  <arg name="frame_timeout" default="2.0" doc="seconds without an RGB-D frame before arm_node stops"/>
  <arg name="sim" default="true" doc="start arm_sim_node"/>
  <arg name="seed" default="0" doc="simulator: sensor noise seed"/>
  <arg name="view" default="0" doc="simulator: front view 0..9"/>
  <arg name="rate" default="5.0" doc="simulator: frames per second"/>
  <arg name="ns" default="arm" doc="namespace of both nodes"/>
  <group ns="$(arg ns)">
    <node pkg="robovision_ros" type="arm_node" name="arm_node" output="screen" required="true">
      <param name="scenario" value="$(arg scenario)"/>
      <param name="scene" value="$(arg scene)"/>
      <param name="input" value="$(arg input)"/>
      <param name="frame_timeout" value="$(arg frame_timeout)"/>
    </node>
    <node if="$(arg sim)" pkg="robovision_ros" type="arm_sim_node" name="arm_sim_node" output="screen">
      <param name="scenario" value="$(arg scenario)"/>
      <param name="scene" value="$(arg scene)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="view" value="$(arg view)"/>
      <param name="rate" value="$(arg rate)"/>
    </node>
  </group>
</launch>

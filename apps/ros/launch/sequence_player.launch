<!-- Replays a sequence folder (omni_sim output) as ROS topics in the namespace of one robot. -->
<launch>
  <arg name="sequence" doc="sequence folder (Multi-FoV layout with imu0/data.csv)"/>
  <arg name="robot" default="flypi" doc="namespace of the robot the topics are for"/>
  <arg name="rate" default="1.0" doc="replay speed factor (1 = real time)"/>
  <arg name="wait_for_subscribers" default="1" doc="subscribers per topic to wait for before the replay starts"/>
  <group ns="$(arg robot)">
    <node pkg="robovision_ros" type="sequence_player" name="sequence_player" output="screen" required="true">
      <param name="sequence" value="$(arg sequence)"/>
      <param name="rate" value="$(arg rate)"/>
      <param name="wait_for_subscribers" value="$(arg wait_for_subscribers)"/>
    </node>
  </group>
</launch>

<!-- The flypi node (robot.launch with app=flypi); with a sequence given, the player feeds it. -->
<launch>
  <arg name="config" doc="flypi YAML (the file 'flypi --config' reads)"/>
  <arg name="calibration" default="" doc="OCamCalib file; empty = the one the config names"/>
  <arg name="mask" default="" doc="optional valid-pixel mask PNG (a sequence's info/mask.png)"/>
  <arg name="rig" default="" doc="optional cam0/sensor.yaml: its camera-to-body T_BS replaces the config's"/>
  <arg name="robot" default="flypi" doc="namespace: one per robot"/>
  <arg name="sequence" default="" doc="optional sequence folder to replay into the node"/>
  <arg name="rate" default="1.0" doc="replay speed factor"/>
  <include file="$(find robovision_ros)/launch/robot.launch" pass_all_args="true">
    <arg name="app" value="flypi"/>
  </include>
</launch>

<!-- The estimator of one robot app (flypi or wheelpi) in its own namespace; with a sequence given, the player feeds it. -->
<launch>
  <arg name="app" doc="flypi or wheelpi"/>
  <arg name="config" doc="the app's YAML (the file the file-mode program reads with --config)"/>
  <arg name="calibration" default="" doc="OCamCalib file; empty = the one the config names"/>
  <arg name="mask" default="" doc="optional valid-pixel mask PNG (a sequence's info/mask.png)"/>
  <arg name="rig" default="" doc="optional cam0/sensor.yaml: its camera-to-body T_BS replaces the config's"/>
  <arg name="robot" default="$(arg app)" doc="namespace: one per robot"/>
  <arg name="sequence" default="" doc="optional sequence folder to replay into the node"/>
  <arg name="rate" default="1.0" doc="replay speed factor"/>
  <group ns="$(arg robot)">
    <node pkg="robovision_ros" type="$(arg app)_node" name="$(arg app)_node" output="screen" required="true">
      <param name="config" value="$(arg config)"/>
      <param name="calibration" value="$(arg calibration)"/>
      <param name="mask" value="$(arg mask)"/>
      <param name="rig" value="$(arg rig)"/>
      <param name="odom_frame" value="$(arg robot)/odom"/>
      <param name="base_frame" value="$(arg robot)/base_link"/>
      <param name="camera_frame" value="$(arg robot)/omni_camera"/>
    </node>
  </group>
  <include if="$(eval sequence != '')" file="$(find robovision_ros)/launch/sequence_player.launch">
    <arg name="sequence" value="$(arg sequence)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="rate" value="$(arg rate)"/>
  </include>
</launch>

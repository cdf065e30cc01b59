<!--
  antnav scene (MODEL R2, R3, R5, R9): the world, the robot at a start pose, its 67
  rangefinders (rays visible in `python -m mujoco.viewer --mjcf` this file) and touch
  sensors, two cameras. Generated; do not edit. Written by:
    antnav scene --world empty --out models/empty.xml
-->
<mujoco model="antnav_empty">
  <option timestep="0.0050000000000000001" integrator="implicitfast"/>
  <visual>
    <rgba rangefinder="1 0.75 0 0.45000000000000001"/>
  </visual>
  <default>
    <default class="/">
      <default class="repulsive">
        <geom type="box" rgba="0.10000000000000001 0.20000000000000001 0.90000000000000002 1"/>
      </default>
      <default class="attractive">
        <geom type="box" size="0.10000000000000001 0.10000000000000001 0.050000000000000003" rgba="0.94999999999999996 0.84999999999999998 0.10000000000000001 1"/>
      </default>
    </default>
    <default class="robot/">
      <default class="robot/robot">
        <geom group="3" friction="1 0.0050000000000000001 0.0001" rgba="0.14999999999999999 0.59999999999999998 0.20000000000000001 1"/>
        <default class="robot/wheel">
          <joint type="hinge" axis="0 1 0" armature="0.0001" damping="0.00050000000000000001"/>
          <geom type="cylinder" size="0.029999999999999999 0.0080000000000000002" mass="0.02" zaxis="0 1 0" rgba="0.10000000000000001 0.10000000000000001 0.10000000000000001 1"/>
        </default>
        <default class="robot/caster">
          <geom type="sphere" condim="1" priority="1" size="0.01" rgba="0.29999999999999999 0.29999999999999999 0.29999999999999999 1"/>
        </default>
        <default class="robot/rangefinder">
          <site type="sphere" group="4" size="0.0030000000000000001" rgba="1 0.5 0 1"/>
        </default>
        <default class="robot/touch">
          <site type="box" group="5" size="0.01 0.00238044390895848 0.029999999999999999" rgba="1 0 0 0.20000000000000001"/>
        </default>
        <default class="robot/touch_back">
          <site type="box" group="5" size="0.074999999999999997 0.074999999999999997 0.029999999999999999" rgba="1 0 0 0.10000000000000001"/>
        </default>
      </default>
    </default>
  </default>
  <worldbody>
    <light name="sun" class="/" directional="true" pos="0 0 5" dir="0 0 -1"/>
    <geom name="floor" class="/" type="plane" contype="1" conaffinity="0" group="2" size="2.5 2.5 0.10000000000000001" margin="0" gap="0" rgba="0.84999999999999998 0.84999999999999998 0.84999999999999998 1"/>
    <body name="walls" childclass="repulsive">
      <geom name="wall_north" contype="2" conaffinity="0" group="0" size="2.1000000000000001 0.050000000000000003 0.050000000000000003" margin="0" gap="0" pos="0 2.0499999999999998 0.050000000000000003"/>
      <geom name="wall_south" contype="2" conaffinity="0" group="0" size="2.1000000000000001 0.050000000000000003 0.050000000000000003" margin="0" gap="0" pos="0 -2.0499999999999998 0.050000000000000003"/>
      <geom name="wall_east" contype="2" conaffinity="0" group="0" size="0.050000000000000003 2 0.050000000000000003" margin="0" gap="0" pos="2.0499999999999998 0 0.050000000000000003"/>
      <geom name="wall_west" contype="2" conaffinity="0" group="0" size="0.050000000000000003 2 0.050000000000000003" margin="0" gap="0" pos="-2.0499999999999998 0 0.050000000000000003"/>
    </body>
    <body name="target_0" childclass="attractive" pos="-1 1 0.050000000000000003" mocap="true">
      <geom name="target_0" contype="4" conaffinity="0" group="1" margin="-1" gap="1"/>
    </body>
    <body name="target_1" childclass="attractive" pos="1 -1 0.050000000000000003" mocap="true">
      <geom name="target_1" contype="4" conaffinity="0" group="1" margin="-1" gap="1"/>
    </body>
    <body pos="0 0 0" quat="0.70710678118654757 0 0 0.70710678118654746" name="robot/">
      <joint name="robot/x/" class="/" type="slide" axis="1 0 0"/>
      <joint name="robot/y/" class="/" type="slide" axis="0 1 0"/>
      <joint name="robot/z/" class="/" type="slide" axis="0 0 1"/>
      <joint name="robot/yaw/" class="/" type="hinge" axis="0 0 1"/>
      <body name="robot/chassis" childclass="robot/robot">
        <inertial pos="-0.014999999999999999 0 0.035000000000000003" mass="0.40000000000000002" diaginertia="0.0011000000000000001 0.0011000000000000001 0.002"/>
        <geom name="robot/disc" type="cylinder" contype="0" conaffinity="6" group="2" size="0.10000000000000001 0.02" margin="0" gap="0.032000000000000001" pos="0 0 0.050000000000000003"/>
        <geom name="robot/caster" class="robot/caster" contype="0" conaffinity="1" group="2" margin="0" gap="0" pos="-0.070000000000000007 0 0.01"/>
        <site name="robot/sensor_plane" group="3" pos="0 0 0.050000000000000003" size="0.0050000000000000001"/>
        <site name="robot/heading" group="3" pos="0.089999999999999997 0 0.070999999999999994" size="0.0080000000000000002" rgba="1 1 1 1"/>
        <site name="robot/rim_0" class="robot/rangefinder" pos="6.1232339957367702e-18 -0.10000000000000001 0.050000000000000003" zaxis="6.1232339957367697e-17 -1 0"/>
        <site name="robot/rim_1" class="robot/rangefinder" pos="0.0047581915823742401 -0.099886733918300802 0.050000000000000003" zaxis="0.047581915823742403 -0.99886733918300796 0"/>
        <site name="robot/rim_2" class="robot/rangefinder" pos="0.0095056043304182596 -0.099547192257308501 0.050000000000000003" zaxis="0.095056043304182603 -0.99547192257308503 0"/>
        <site name="robot/rim_3" class="robot/rangefinder" pos="0.0142314838273285 -0.098982144188093299 0.050000000000000003" zaxis="0.142314838273285 -0.98982144188093302 0"/>
        <site name="robot/rim_4" class="robot/rangefinder" pos="0.018925124436041 -0.098192869726270698 0.050000000000000003" zaxis="0.18925124436040999 -0.98192869726270704 0"/>
        <site name="robot/rim_5" class="robot/rangefinder" pos="0.023575893550942702 -0.097181156832354204 0.050000000000000003" zaxis="0.235758935509427 -0.97181156832354199 0"/>
        <site name="robot/rim_6" class="robot/rangefinder" pos="0.028173255684143 -0.095949297361449706 0.050000000000000003" zaxis="0.28173255684143 -0.95949297361449704 0"/>
        <site name="robot/rim_7" class="robot/rangefinder" pos="0.032706796331742199 -0.094500081871466898 0.050000000000000003" zaxis="0.32706796331742199 -0.94500081871466801 0"/>
        <site name="robot/rim_8" class="robot/rangefinder" pos="0.037166245566032798 -0.092836793301607295 0.050000000000000003" zaxis="0.37166245566032802 -0.92836793301607301 0"/>
        <site name="robot/rim_9" class="robot/rangefinder" pos="0.041541501300188598 -0.090963199535451802 0.050000000000000003" zaxis="0.41541501300188599 -0.909631995354518 0"/>
        <site name="robot/rim_10" class="robot/rangefinder" pos="0.045822652172741 -0.088883544865492395 0.050000000000000003" zaxis="0.45822652172741002 -0.88883544865492303 0"/>
        <site name="robot/rim_11" class="robot/rangefinder" pos="0.050000000000000003 -0.086602540378443907 0.050000000000000003" zaxis="0.5 -0.86602540378443904 0"/>
        <site name="robot/rim_12" class="robot/rangefinder" pos="0.054064081745559801 -0.084125353283118098 0.050000000000000003" zaxis="0.540640817455598 -0.84125353283118098 0"/>
        <site name="robot/rim_13" class="robot/rangefinder" pos="0.058005690957119799 -0.081457595205033595 0.050000000000000003" zaxis="0.58005690957119804 -0.81457595205033595 0"/>
        <site name="robot/rim_14" class="robot/rangefinder" pos="0.061815898622060501 -0.078605309474278795 0.050000000000000003" zaxis="0.61815898622060494 -0.78605309474278795 0"/>
        <site name="robot/rim_15" class="robot/rangefinder" pos="0.065486073394528499 -0.075574957435425805 0.050000000000000003" zaxis="0.65486073394528499 -0.75574957435425805 0"/>
        <site name="robot/rim_16" class="robot/rangefinder" pos="0.069007901148211204 -0.072373403810506998 0.050000000000000003" zaxis="0.69007901148211204 -0.72373403810506998 0"/>
        <site name="robot/rim_17" class="robot/rangefinder" pos="0.072373403810506998 -0.069007901148211204 0.050000000000000003" zaxis="0.72373403810506998 -0.69007901148211204 0"/>
        <site name="robot/rim_18" class="robot/rangefinder" pos="0.075574957435425805 -0.065486073394528499 0.050000000000000003" zaxis="0.75574957435425805 -0.65486073394528499 0"/>
        <site name="robot/rim_19" class="robot/rangefinder" pos="0.078605309474278795 -0.061815898622060501 0.050000000000000003" zaxis="0.78605309474278795 -0.61815898622060494 0"/>
        <site name="robot/rim_20" class="robot/rangefinder" pos="0.081457595205033595 -0.058005690957119799 0.050000000000000003" zaxis="0.81457595205033595 -0.58005690957119804 0"/>
        <site name="robot/rim_21" class="robot/rangefinder" pos="0.084125353283118098 -0.054064081745559801 0.050000000000000003" zaxis="0.84125353283118098 -0.540640817455598 0"/>
        <site name="robot/rim_22" class="robot/rangefinder" pos="0.086602540378443907 -0.050000000000000003 0.050000000000000003" zaxis="0.86602540378443904 -0.5 0"/>
        <site name="robot/rim_23" class="robot/rangefinder" pos="0.088883544865492395 -0.045822652172741 0.050000000000000003" zaxis="0.88883544865492303 -0.45822652172741002 0"/>
        <site name="robot/rim_24" class="robot/rangefinder" pos="0.090963199535451802 -0.041541501300188598 0.050000000000000003" zaxis="0.909631995354518 -0.41541501300188599 0"/>
        <site name="robot/rim_25" class="robot/rangefinder" pos="0.092836793301607295 -0.0371662455660327 0.050000000000000003" zaxis="0.92836793301607301 -0.37166245566032702 0"/>
        <site name="robot/rim_26" class="robot/rangefinder" pos="0.094500081871466898 -0.032706796331742199 0.050000000000000003" zaxis="0.94500081871466801 -0.32706796331742199 0"/>
        <site name="robot/rim_27" class="robot/rangefinder" pos="0.095949297361449706 -0.028173255684143 0.050000000000000003" zaxis="0.95949297361449704 -0.28173255684143 0"/>
        <site name="robot/rim_28" class="robot/rangefinder" pos="0.097181156832354204 -0.023575893550942702 0.050000000000000003" zaxis="0.97181156832354199 -0.235758935509427 0"/>
        <site name="robot/rim_29" class="robot/rangefinder" pos="0.098192869726270698 -0.018925124436041 0.050000000000000003" zaxis="0.98192869726270704 -0.18925124436040999 0"/>
        <site name="robot/rim_30" class="robot/rangefinder" pos="0.098982144188093299 -0.0142314838273285 0.050000000000000003" zaxis="0.98982144188093302 -0.142314838273285 0"/>
        <site name="robot/rim_31" class="robot/rangefinder" pos="0.099547192257308501 -0.0095056043304182596 0.050000000000000003" zaxis="0.99547192257308503 -0.095056043304182603 0"/>
        <site name="robot/rim_32" class="robot/rangefinder" pos="0.099886733918300802 -0.0047581915823742401 0.050000000000000003" zaxis="0.99886733918300796 -0.047581915823742403 0"/>
        <site name="robot/rim_33" class="robot/rangefinder" pos="0.10000000000000001 0 0.050000000000000003" zaxis="1 0 0"/>
        <site name="robot/rim_34" class="robot/rangefinder" pos="0.099886733918300802 0.0047581915823742401 0.050000000000000003" zaxis="0.99886733918300796 0.047581915823742403 0"/>
        <site name="robot/rim_35" class="robot/rangefinder" pos="0.099547192257308501 0.0095056043304182596 0.050000000000000003" zaxis="0.99547192257308503 0.095056043304182603 0"/>
        <site name="robot/rim_36" class="robot/rangefinder" pos="0.098982144188093299 0.0142314838273285 0.050000000000000003" zaxis="0.98982144188093302 0.142314838273285 0"/>
        <site name="robot/rim_37" class="robot/rangefinder" pos="0.098192869726270698 0.018925124436041 0.050000000000000003" zaxis="0.98192869726270704 0.18925124436040999 0"/>
        <site name="robot/rim_38" class="robot/rangefinder" pos="0.097181156832354204 0.023575893550942702 0.050000000000000003" zaxis="0.97181156832354199 0.235758935509427 0"/>
        <site name="robot/rim_39" class="robot/rangefinder" pos="0.095949297361449706 0.028173255684143 0.050000000000000003" zaxis="0.95949297361449704 0.28173255684143 0"/>
        <site name="robot/rim_40" class="robot/rangefinder" pos="0.094500081871466898 0.032706796331742199 0.050000000000000003" zaxis="0.94500081871466801 0.32706796331742199 0"/>
        <site name="robot/rim_41" class="robot/rangefinder" pos="0.092836793301607295 0.0371662455660327 0.050000000000000003" zaxis="0.92836793301607301 0.37166245566032702 0"/>
        <site name="robot/rim_42" class="robot/rangefinder" pos="0.090963199535451802 0.041541501300188598 0.050000000000000003" zaxis="0.909631995354518 0.41541501300188599 0"/>
        <site name="robot/rim_43" class="robot/rangefinder" pos="0.088883544865492395 0.045822652172741 0.050000000000000003" zaxis="0.88883544865492303 0.45822652172741002 0"/>
        <site name="robot/rim_44" class="robot/rangefinder" pos="0.086602540378443907 0.050000000000000003 0.050000000000000003" zaxis="0.86602540378443904 0.5 0"/>
        <site name="robot/rim_45" class="robot/rangefinder" pos="0.084125353283118098 0.054064081745559801 0.050000000000000003" zaxis="0.84125353283118098 0.540640817455598 0"/>
        <site name="robot/rim_46" class="robot/rangefinder" pos="0.081457595205033595 0.058005690957119799 0.050000000000000003" zaxis="0.81457595205033595 0.58005690957119804 0"/>
        <site name="robot/rim_47" class="robot/rangefinder" pos="0.078605309474278698 0.061815898622060501 0.050000000000000003" zaxis="0.78605309474278695 0.61815898622060494 0"/>
        <site name="robot/rim_48" class="robot/rangefinder" pos="0.075574957435425805 0.065486073394528499 0.050000000000000003" zaxis="0.75574957435425805 0.65486073394528499 0"/>
        <site name="robot/rim_49" class="robot/rangefinder" pos="0.072373403810506998 0.069007901148211204 0.050000000000000003" zaxis="0.72373403810506998 0.69007901148211204 0"/>
        <site name="robot/rim_50" class="robot/rangefinder" pos="0.069007901148211204 0.072373403810506998 0.050000000000000003" zaxis="0.69007901148211204 0.72373403810506998 0"/>
        <site name="robot/rim_51" class="robot/rangefinder" pos="0.065486073394528499 0.075574957435425805 0.050000000000000003" zaxis="0.65486073394528499 0.75574957435425805 0"/>
        <site name="robot/rim_52" class="robot/rangefinder" pos="0.061815898622060501 0.078605309474278698 0.050000000000000003" zaxis="0.61815898622060494 0.78605309474278695 0"/>
        <site name="robot/rim_53" class="robot/rangefinder" pos="0.058005690957119799 0.081457595205033595 0.050000000000000003" zaxis="0.58005690957119804 0.81457595205033595 0"/>
        <site name="robot/rim_54" class="robot/rangefinder" pos="0.054064081745559697 0.084125353283118098 0.050000000000000003" zaxis="0.540640817455597 0.84125353283118098 0"/>
        <site name="robot/rim_55" class="robot/rangefinder" pos="0.050000000000000003 0.086602540378443907 0.050000000000000003" zaxis="0.5 0.86602540378443904 0"/>
        <site name="robot/rim_56" class="robot/rangefinder" pos="0.045822652172741 0.088883544865492395 0.050000000000000003" zaxis="0.45822652172741002 0.88883544865492303 0"/>
        <site name="robot/rim_57" class="robot/rangefinder" pos="0.041541501300188598 0.090963199535451802 0.050000000000000003" zaxis="0.41541501300188599 0.909631995354518 0"/>
        <site name="robot/rim_58" class="robot/rangefinder" pos="0.037166245566032798 0.092836793301607295 0.050000000000000003" zaxis="0.37166245566032802 0.92836793301607301 0"/>
        <site name="robot/rim_59" class="robot/rangefinder" pos="0.032706796331742199 0.094500081871466898 0.050000000000000003" zaxis="0.32706796331742199 0.94500081871466801 0"/>
        <site name="robot/rim_60" class="robot/rangefinder" pos="0.028173255684143 0.095949297361449706 0.050000000000000003" zaxis="0.28173255684143 0.95949297361449704 0"/>
        <site name="robot/rim_61" class="robot/rangefinder" pos="0.023575893550942702 0.097181156832354204 0.050000000000000003" zaxis="0.235758935509427 0.97181156832354199 0"/>
        <site name="robot/rim_62" class="robot/rangefinder" pos="0.018925124436041 0.098192869726270698 0.050000000000000003" zaxis="0.18925124436040999 0.98192869726270704 0"/>
        <site name="robot/rim_63" class="robot/rangefinder" pos="0.0142314838273285 0.098982144188093299 0.050000000000000003" zaxis="0.142314838273285 0.98982144188093302 0"/>
        <site name="robot/rim_64" class="robot/rangefinder" pos="0.0095056043304182804 0.099547192257308501 0.050000000000000003" zaxis="0.095056043304182797 0.99547192257308503 0"/>
        <site name="robot/rim_65" class="robot/rangefinder" pos="0.0047581915823742202 0.099886733918300802 0.050000000000000003" zaxis="0.047581915823742202 0.99886733918300796 0"/>
        <site name="robot/rim_66" class="robot/rangefinder" pos="6.1232339957367702e-18 0.10000000000000001 0.050000000000000003" zaxis="6.1232339957367697e-17 1 0"/>
        <site name="robot/touch_0" class="robot/touch" pos="6.7355573953104401e-18 -0.11 0.050000000000000003" xyaxes="6.1232339957367697e-17 -1 0 1 6.1232339957367697e-17 0"/>
        <site name="robot/touch_1" class="robot/touch" pos="0.0052340107406116604 -0.109875407310131 0.050000000000000003" xyaxes="0.047581915823742403 -0.99886733918300796 0 0.99886733918300796 0.047581915823742403 0"/>
        <site name="robot/touch_2" class="robot/touch" pos="0.010456164763460099 -0.10950191148303901 0.050000000000000003" xyaxes="0.095056043304182603 -0.99547192257308503 0 0.99547192257308503 0.095056043304182603 0"/>
        <site name="robot/touch_3" class="robot/touch" pos="0.0156546322100614 -0.108880358606903 0.050000000000000003" xyaxes="0.142314838273285 -0.98982144188093302 0 0.98982144188093302 0.142314838273285 0"/>
        <site name="robot/touch_4" class="robot/touch" pos="0.0208176368796451 -0.10801215669889799 0.050000000000000003" xyaxes="0.18925124436040999 -0.98192869726270704 0 0.98192869726270704 0.18925124436040999 0"/>
        <site name="robot/touch_5" class="robot/touch" pos="0.025933482906037 -0.10689927251559 0.050000000000000003" xyaxes="0.235758935509427 -0.97181156832354199 0 0.97181156832354199 0.235758935509427 0"/>
        <site name="robot/touch_6" class="robot/touch" pos="0.030990581252557301 -0.10554422709759501 0.050000000000000003" xyaxes="0.28173255684143 -0.95949297361449704 0 0.95949297361449704 0.28173255684143 0"/>
        <site name="robot/touch_7" class="robot/touch" pos="0.035977475964916399 -0.103950090058614 0.050000000000000003" xyaxes="0.32706796331742199 -0.94500081871466801 0 0.94500081871466801 0.32706796331742199 0"/>
        <site name="robot/touch_8" class="robot/touch" pos="0.040882870122636 -0.102120472631768 0.050000000000000003" xyaxes="0.37166245566032802 -0.92836793301607301 0 0.92836793301607301 0.37166245566032802 0"/>
        <site name="robot/touch_9" class="robot/touch" pos="0.045695651430207498 -0.100059519488997 0.050000000000000003" xyaxes="0.41541501300188599 -0.909631995354518 0 0.909631995354518 0.41541501300188599 0"/>
        <site name="robot/touch_10" class="robot/touch" pos="0.050404917390015201 -0.0977718993520416 0.050000000000000003" xyaxes="0.45822652172741002 -0.88883544865492303 0 0.88883544865492303 0.45822652172741002 0"/>
        <site name="robot/touch_11" class="robot/touch" pos="0.055 -0.095262794416288293 0.050000000000000003" xyaxes="0.5 -0.86602540378443904 0 0.86602540378443904 0.5 0"/>
        <site name="robot/touch_12" class="robot/touch" pos="0.0594704899201157 -0.092537888611429905 0.050000000000000003" xyaxes="0.540640817455598 -0.84125353283118098 0 0.84125353283118098 0.540640817455598 0"/>
        <site name="robot/touch_13" class="robot/touch" pos="0.063806260052831798 -0.089603354725536905 0.050000000000000003" xyaxes="0.58005690957119804 -0.81457595205033595 0 0.81457595205033595 0.58005690957119804 0"/>
        <site name="robot/touch_14" class="robot/touch" pos="0.067997488484266594 -0.086465840421706602 0.050000000000000003" xyaxes="0.61815898622060494 -0.78605309474278795 0 0.78605309474278795 0.61815898622060494 0"/>
        <site name="robot/touch_15" class="robot/touch" pos="0.072034680733981393 -0.083132453178968405 0.050000000000000003" xyaxes="0.65486073394528499 -0.75574957435425805 0 0.75574957435425805 0.65486073394528499 0"/>
        <site name="robot/touch_16" class="robot/touch" pos="0.075908691263032305 -0.079610744191557697 0.050000000000000003" xyaxes="0.69007901148211204 -0.72373403810506998 0 0.72373403810506998 0.69007901148211204 0"/>
        <site name="robot/touch_17" class="robot/touch" pos="0.079610744191557697 -0.075908691263032305 0.050000000000000003" xyaxes="0.72373403810506998 -0.69007901148211204 0 0.69007901148211204 0.72373403810506998 0"/>
        <site name="robot/touch_18" class="robot/touch" pos="0.083132453178968405 -0.072034680733981393 0.050000000000000003" xyaxes="0.75574957435425805 -0.65486073394528499 0 0.65486073394528499 0.75574957435425805 0"/>
        <site name="robot/touch_19" class="robot/touch" pos="0.086465840421706602 -0.067997488484266594 0.050000000000000003" xyaxes="0.78605309474278795 -0.61815898622060494 0 0.61815898622060494 0.78605309474278795 0"/>
        <site name="robot/touch_20" class="robot/touch" pos="0.089603354725536905 -0.063806260052831798 0.050000000000000003" xyaxes="0.81457595205033595 -0.58005690957119804 0 0.58005690957119804 0.81457595205033595 0"/>
        <site name="robot/touch_21" class="robot/touch" pos="0.092537888611429905 -0.0594704899201157 0.050000000000000003" xyaxes="0.84125353283118098 -0.540640817455598 0 0.540640817455598 0.84125353283118098 0"/>
        <site name="robot/touch_22" class="robot/touch" pos="0.095262794416288293 -0.055 0.050000000000000003" xyaxes="0.86602540378443904 -0.5 0 0.5 0.86602540378443904 0"/>
        <site name="robot/touch_23" class="robot/touch" pos="0.0977718993520416 -0.050404917390015097 0.050000000000000003" xyaxes="0.88883544865492303 -0.45822652172741002 0 0.45822652172741002 0.88883544865492303 0"/>
        <site name="robot/touch_24" class="robot/touch" pos="0.100059519488997 -0.045695651430207498 0.050000000000000003" xyaxes="0.909631995354518 -0.41541501300188599 0 0.41541501300188599 0.909631995354518 0"/>
        <site name="robot/touch_25" class="robot/touch" pos="0.102120472631768 -0.040882870122636 0.050000000000000003" xyaxes="0.92836793301607301 -0.37166245566032702 0 0.37166245566032702 0.92836793301607301 0"/>
        <site name="robot/touch_26" class="robot/touch" pos="0.103950090058614 -0.035977475964916399 0.050000000000000003" xyaxes="0.94500081871466801 -0.32706796331742199 0 0.32706796331742199 0.94500081871466801 0"/>
        <site name="robot/touch_27" class="robot/touch" pos="0.10554422709759501 -0.030990581252557301 0.050000000000000003" xyaxes="0.95949297361449704 -0.28173255684143 0 0.28173255684143 0.95949297361449704 0"/>
        <site name="robot/touch_28" class="robot/touch" pos="0.10689927251559 -0.025933482906037 0.050000000000000003" xyaxes="0.97181156832354199 -0.235758935509427 0 0.235758935509427 0.97181156832354199 0"/>
        <site name="robot/touch_29" class="robot/touch" pos="0.10801215669889799 -0.0208176368796451 0.050000000000000003" xyaxes="0.98192869726270704 -0.18925124436040999 0 0.18925124436040999 0.98192869726270704 0"/>
        <site name="robot/touch_30" class="robot/touch" pos="0.108880358606903 -0.0156546322100614 0.050000000000000003" xyaxes="0.98982144188093302 -0.142314838273285 0 0.142314838273285 0.98982144188093302 0"/>
        <site name="robot/touch_31" class="robot/touch" pos="0.10950191148303901 -0.010456164763460099 0.050000000000000003" xyaxes="0.99547192257308503 -0.095056043304182603 0 0.095056043304182603 0.99547192257308503 0"/>
        <site name="robot/touch_32" class="robot/touch" pos="0.109875407310131 -0.0052340107406116604 0.050000000000000003" xyaxes="0.99886733918300796 -0.047581915823742403 0 0.047581915823742403 0.99886733918300796 0"/>
        <site name="robot/touch_33" class="robot/touch" pos="0.11 0 0.050000000000000003" xyaxes="1 0 0 -0 1 0"/>
        <site name="robot/touch_34" class="robot/touch" pos="0.109875407310131 0.0052340107406116604 0.050000000000000003" xyaxes="0.99886733918300796 0.047581915823742403 0 -0.047581915823742403 0.99886733918300796 0"/>
        <site name="robot/touch_35" class="robot/touch" pos="0.10950191148303901 0.010456164763460099 0.050000000000000003" xyaxes="0.99547192257308503 0.095056043304182603 0 -0.095056043304182603 0.99547192257308503 0"/>
        <site name="robot/touch_36" class="robot/touch" pos="0.108880358606903 0.0156546322100614 0.050000000000000003" xyaxes="0.98982144188093302 0.142314838273285 0 -0.142314838273285 0.98982144188093302 0"/>
        <site name="robot/touch_37" class="robot/touch" pos="0.10801215669889799 0.0208176368796451 0.050000000000000003" xyaxes="0.98192869726270704 0.18925124436040999 0 -0.18925124436040999 0.98192869726270704 0"/>
        <site name="robot/touch_38" class="robot/touch" pos="0.10689927251559 0.025933482906037 0.050000000000000003" xyaxes="0.97181156832354199 0.235758935509427 0 -0.235758935509427 0.97181156832354199 0"/>
        <site name="robot/touch_39" class="robot/touch" pos="0.10554422709759501 0.030990581252557301 0.050000000000000003" xyaxes="0.95949297361449704 0.28173255684143 0 -0.28173255684143 0.95949297361449704 0"/>
        <site name="robot/touch_40" class="robot/touch" pos="0.103950090058614 0.035977475964916399 0.050000000000000003" xyaxes="0.94500081871466801 0.32706796331742199 0 -0.32706796331742199 0.94500081871466801 0"/>
        <site name="robot/touch_41" class="robot/touch" pos="0.102120472631768 0.040882870122636 0.050000000000000003" xyaxes="0.92836793301607301 0.37166245566032702 0 -0.37166245566032702 0.92836793301607301 0"/>
        <site name="robot/touch_42" class="robot/touch" pos="0.100059519488997 0.045695651430207498 0.050000000000000003" xyaxes="0.909631995354518 0.41541501300188599 0 -0.41541501300188599 0.909631995354518 0"/>
        <site name="robot/touch_43" class="robot/touch" pos="0.0977718993520416 0.050404917390015097 0.050000000000000003" xyaxes="0.88883544865492303 0.45822652172741002 0 -0.45822652172741002 0.88883544865492303 0"/>
        <site name="robot/touch_44" class="robot/touch" pos="0.095262794416288293 0.055 0.050000000000000003" xyaxes="0.86602540378443904 0.5 0 -0.5 0.86602540378443904 0"/>
        <site name="robot/touch_45" class="robot/touch" pos="0.092537888611429905 0.0594704899201157 0.050000000000000003" xyaxes="0.84125353283118098 0.540640817455598 0 -0.540640817455598 0.84125353283118098 0"/>
        <site name="robot/touch_46" class="robot/touch" pos="0.089603354725536905 0.063806260052831798 0.050000000000000003" xyaxes="0.81457595205033595 0.58005690957119804 0 -0.58005690957119804 0.81457595205033595 0"/>
        <site name="robot/touch_47" class="robot/touch" pos="0.086465840421706602 0.067997488484266594 0.050000000000000003" xyaxes="0.78605309474278695 0.61815898622060494 0 -0.61815898622060494 0.78605309474278695 0"/>
        <site name="robot/touch_48" class="robot/touch" pos="0.083132453178968405 0.072034680733981393 0.050000000000000003" xyaxes="0.75574957435425805 0.65486073394528499 0 -0.65486073394528499 0.75574957435425805 0"/>
        <site name="robot/touch_49" class="robot/touch" pos="0.079610744191557697 0.075908691263032305 0.050000000000000003" xyaxes="0.72373403810506998 0.69007901148211204 0 -0.69007901148211204 0.72373403810506998 0"/>
        <site name="robot/touch_50" class="robot/touch" pos="0.075908691263032305 0.079610744191557697 0.050000000000000003" xyaxes="0.69007901148211204 0.72373403810506998 0 -0.72373403810506998 0.69007901148211204 0"/>
        <site name="robot/touch_51" class="robot/touch" pos="0.072034680733981393 0.083132453178968405 0.050000000000000003" xyaxes="0.65486073394528499 0.75574957435425805 0 -0.75574957435425805 0.65486073394528499 0"/>
        <site name="robot/touch_52" class="robot/touch" pos="0.067997488484266594 0.086465840421706602 0.050000000000000003" xyaxes="0.61815898622060494 0.78605309474278695 0 -0.78605309474278695 0.61815898622060494 0"/>
        <site name="robot/touch_53" class="robot/touch" pos="0.063806260052831798 0.089603354725536905 0.050000000000000003" xyaxes="0.58005690957119804 0.81457595205033595 0 -0.81457595205033595 0.58005690957119804 0"/>
        <site name="robot/touch_54" class="robot/touch" pos="0.0594704899201157 0.092537888611429905 0.050000000000000003" xyaxes="0.540640817455597 0.84125353283118098 0 -0.84125353283118098 0.540640817455597 0"/>
        <site name="robot/touch_55" class="robot/touch" pos="0.055 0.095262794416288293 0.050000000000000003" xyaxes="0.5 0.86602540378443904 0 -0.86602540378443904 0.5 0"/>
        <site name="robot/touch_56" class="robot/touch" pos="0.050404917390015201 0.0977718993520416 0.050000000000000003" xyaxes="0.45822652172741002 0.88883544865492303 0 -0.88883544865492303 0.45822652172741002 0"/>
        <site name="robot/touch_57" class="robot/touch" pos="0.045695651430207498 0.100059519488997 0.050000000000000003" xyaxes="0.41541501300188599 0.909631995354518 0 -0.909631995354518 0.41541501300188599 0"/>
        <site name="robot/touch_58" class="robot/touch" pos="0.040882870122636 0.102120472631768 0.050000000000000003" xyaxes="0.37166245566032802 0.92836793301607301 0 -0.92836793301607301 0.37166245566032802 0"/>
        <site name="robot/touch_59" class="robot/touch" pos="0.035977475964916399 0.103950090058614 0.050000000000000003" xyaxes="0.32706796331742199 0.94500081871466801 0 -0.94500081871466801 0.32706796331742199 0"/>
        <site name="robot/touch_60" class="robot/touch" pos="0.030990581252557301 0.10554422709759501 0.050000000000000003" xyaxes="0.28173255684143 0.95949297361449704 0 -0.95949297361449704 0.28173255684143 0"/>
        <site name="robot/touch_61" class="robot/touch" pos="0.025933482906037 0.10689927251559 0.050000000000000003" xyaxes="0.235758935509427 0.97181156832354199 0 -0.97181156832354199 0.235758935509427 0"/>
        <site name="robot/touch_62" class="robot/touch" pos="0.0208176368796451 0.10801215669889799 0.050000000000000003" xyaxes="0.18925124436040999 0.98192869726270704 0 -0.98192869726270704 0.18925124436040999 0"/>
        <site name="robot/touch_63" class="robot/touch" pos="0.0156546322100614 0.108880358606903 0.050000000000000003" xyaxes="0.142314838273285 0.98982144188093302 0 -0.98982144188093302 0.142314838273285 0"/>
        <site name="robot/touch_64" class="robot/touch" pos="0.010456164763460099 0.10950191148303901 0.050000000000000003" xyaxes="0.095056043304182797 0.99547192257308503 0 -0.99547192257308503 0.095056043304182797 0"/>
        <site name="robot/touch_65" class="robot/touch" pos="0.0052340107406116396 0.109875407310131 0.050000000000000003" xyaxes="0.047581915823742202 0.99886733918300796 0 -0.99886733918300796 0.047581915823742202 0"/>
        <site name="robot/touch_66" class="robot/touch" pos="6.7355573953104401e-18 0.11 0.050000000000000003" xyaxes="6.1232339957367697e-17 1 0 -1 6.1232339957367697e-17 0"/>
        <site name="robot/touch_back_right" class="robot/touch_back" pos="-0.074999999999999997 -0.074999999999999997 0.050000000000000003"/>
        <site name="robot/touch_back_left" class="robot/touch_back" pos="-0.074999999999999997 0.074999999999999997 0.050000000000000003"/>
        <body name="robot/left_wheel" pos="0 0.074999999999999997 0.029999999999999999">
          <joint name="robot/left_wheel" class="robot/wheel"/>
          <geom name="robot/left_wheel" class="robot/wheel" contype="0" conaffinity="1" group="2" margin="0" gap="0"/>
        </body>
        <body name="robot/right_wheel" pos="0 -0.074999999999999997 0.029999999999999999">
          <joint name="robot/right_wheel" class="robot/wheel"/>
          <geom name="robot/right_wheel" class="robot/wheel" contype="0" conaffinity="1" group="2" margin="0" gap="0"/>
        </body>
        <camera name="robot/follow" pos="-0.80000000000000004 0 0.5" xyaxes="0 -1 0 0.5 0 0.8660254037844386" mode="trackcom"/>
      </body>
    </body>
    <camera name="overview" class="/" pos="0 -3.2301628765655117 5.5948062189343037" xyaxes="1 0 0 0 0.86602540378443871 0.49999999999999994"/>
  </worldbody>
  <actuator>
    <velocity name="robot/left_wheel" class="robot/" ctrlrange="-40 40" forcerange="-0.20000000000000001 0.20000000000000001" joint="robot/left_wheel" kv="0.050000000000000003"/>
    <velocity name="robot/right_wheel" class="robot/" ctrlrange="-40 40" forcerange="-0.20000000000000001 0.20000000000000001" joint="robot/right_wheel" kv="0.050000000000000003"/>
  </actuator>
  <sensor>
    <rangefinder name="robot/range_0" cutoff="0.80000000000000004" site="robot/rim_0"/>
    <rangefinder name="robot/range_1" cutoff="0.80000000000000004" site="robot/rim_1"/>
    <rangefinder name="robot/range_2" cutoff="0.80000000000000004" site="robot/rim_2"/>
    <rangefinder name="robot/range_3" cutoff="0.80000000000000004" site="robot/rim_3"/>
    <rangefinder name="robot/range_4" cutoff="0.80000000000000004" site="robot/rim_4"/>
    <rangefinder name="robot/range_5" cutoff="0.80000000000000004" site="robot/rim_5"/>
    <rangefinder name="robot/range_6" cutoff="0.80000000000000004" site="robot/rim_6"/>
    <rangefinder name="robot/range_7" cutoff="0.80000000000000004" site="robot/rim_7"/>
    <rangefinder name="robot/range_8" cutoff="0.80000000000000004" site="robot/rim_8"/>
    <rangefinder name="robot/range_9" cutoff="0.80000000000000004" site="robot/rim_9"/>
    <rangefinder name="robot/range_10" cutoff="0.80000000000000004" site="robot/rim_10"/>
    <rangefinder name="robot/range_11" cutoff="0.80000000000000004" site="robot/rim_11"/>
    <rangefinder name="robot/range_12" cutoff="0.80000000000000004" site="robot/rim_12"/>
    <rangefinder name="robot/range_13" cutoff="0.80000000000000004" site="robot/rim_13"/>
    <rangefinder name="robot/range_14" cutoff="0.80000000000000004" site="robot/rim_14"/>
    <rangefinder name="robot/range_15" cutoff="0.80000000000000004" site="robot/rim_15"/>
    <rangefinder name="robot/range_16" cutoff="0.80000000000000004" site="robot/rim_16"/>
    <rangefinder name="robot/range_17" cutoff="0.80000000000000004" site="robot/rim_17"/>
    <rangefinder name="robot/range_18" cutoff="0.80000000000000004" site="robot/rim_18"/>
    <rangefinder name="robot/range_19" cutoff="0.80000000000000004" site="robot/rim_19"/>
    <rangefinder name="robot/range_20" cutoff="0.80000000000000004" site="robot/rim_20"/>
    <rangefinder name="robot/range_21" cutoff="0.80000000000000004" site="robot/rim_21"/>
    <rangefinder name="robot/range_22" cutoff="0.80000000000000004" site="robot/rim_22"/>
    <rangefinder name="robot/range_23" cutoff="0.80000000000000004" site="robot/rim_23"/>
    <rangefinder name="robot/range_24" cutoff="0.80000000000000004" site="robot/rim_24"/>
    <rangefinder name="robot/range_25" cutoff="0.80000000000000004" site="robot/rim_25"/>
    <rangefinder name="robot/range_26" cutoff="0.80000000000000004" site="robot/rim_26"/>
    <rangefinder name="robot/range_27" cutoff="0.80000000000000004" site="robot/rim_27"/>
    <rangefinder name="robot/range_28" cutoff="0.80000000000000004" site="robot/rim_28"/>
    <rangefinder name="robot/range_29" cutoff="0.80000000000000004" site="robot/rim_29"/>
    <rangefinder name="robot/range_30" cutoff="0.80000000000000004" site="robot/rim_30"/>
    <rangefinder name="robot/range_31" cutoff="0.80000000000000004" site="robot/rim_31"/>
    <rangefinder name="robot/range_32" cutoff="0.80000000000000004" site="robot/rim_32"/>
    <rangefinder name="robot/range_33" cutoff="0.80000000000000004" site="robot/rim_33"/>
    <rangefinder name="robot/range_34" cutoff="0.80000000000000004" site="robot/rim_34"/>
    <rangefinder name="robot/range_35" cutoff="0.80000000000000004" site="robot/rim_35"/>
    <rangefinder name="robot/range_36" cutoff="0.80000000000000004" site="robot/rim_36"/>
    <rangefinder name="robot/range_37" cutoff="0.80000000000000004" site="robot/rim_37"/>
    <rangefinder name="robot/range_38" cutoff="0.80000000000000004" site="robot/rim_38"/>
    <rangefinder name="robot/range_39" cutoff="0.80000000000000004" site="robot/rim_39"/>
    <rangefinder name="robot/range_40" cutoff="0.80000000000000004" site="robot/rim_40"/>
    <rangefinder name="robot/range_41" cutoff="0.80000000000000004" site="robot/rim_41"/>
    <rangefinder name="robot/range_42" cutoff="0.80000000000000004" site="robot/rim_42"/>
    <rangefinder name="robot/range_43" cutoff="0.80000000000000004" site="robot/rim_43"/>
    <rangefinder name="robot/range_44" cutoff="0.80000000000000004" site="robot/rim_44"/>
    <rangefinder name="robot/range_45" cutoff="0.80000000000000004" site="robot/rim_45"/>
    <rangefinder name="robot/range_46" cutoff="0.80000000000000004" site="robot/rim_46"/>
    <rangefinder name="robot/range_47" cutoff="0.80000000000000004" site="robot/rim_47"/>
    <rangefinder name="robot/range_48" cutoff="0.80000000000000004" site="robot/rim_48"/>
    <rangefinder name="robot/range_49" cutoff="0.80000000000000004" site="robot/rim_49"/>
    <rangefinder name="robot/range_50" cutoff="0.80000000000000004" site="robot/rim_50"/>
    <rangefinder name="robot/range_51" cutoff="0.80000000000000004" site="robot/rim_51"/>
    <rangefinder name="robot/range_52" cutoff="0.80000000000000004" site="robot/rim_52"/>
    <rangefinder name="robot/range_53" cutoff="0.80000000000000004" site="robot/rim_53"/>
    <rangefinder name="robot/range_54" cutoff="0.80000000000000004" site="robot/rim_54"/>
    <rangefinder name="robot/range_55" cutoff="0.80000000000000004" site="robot/rim_55"/>
    <rangefinder name="robot/range_56" cutoff="0.80000000000000004" site="robot/rim_56"/>
    <rangefinder name="robot/range_57" cutoff="0.80000000000000004" site="robot/rim_57"/>
    <rangefinder name="robot/range_58" cutoff="0.80000000000000004" site="robot/rim_58"/>
    <rangefinder name="robot/range_59" cutoff="0.80000000000000004" site="robot/rim_59"/>
    <rangefinder name="robot/range_60" cutoff="0.80000000000000004" site="robot/rim_60"/>
    <rangefinder name="robot/range_61" cutoff="0.80000000000000004" site="robot/rim_61"/>
    <rangefinder name="robot/range_62" cutoff="0.80000000000000004" site="robot/rim_62"/>
    <rangefinder name="robot/range_63" cutoff="0.80000000000000004" site="robot/rim_63"/>
    <rangefinder name="robot/range_64" cutoff="0.80000000000000004" site="robot/rim_64"/>
    <rangefinder name="robot/range_65" cutoff="0.80000000000000004" site="robot/rim_65"/>
    <rangefinder name="robot/range_66" cutoff="0.80000000000000004" site="robot/rim_66"/>
    <touch name="robot/touch_0" site="robot/touch_0"/>
    <touch name="robot/touch_1" site="robot/touch_1"/>
    <touch name="robot/touch_2" site="robot/touch_2"/>
    <touch name="robot/touch_3" site="robot/touch_3"/>
    <touch name="robot/touch_4" site="robot/touch_4"/>
    <touch name="robot/touch_5" site="robot/touch_5"/>
    <touch name="robot/touch_6" site="robot/touch_6"/>
    <touch name="robot/touch_7" site="robot/touch_7"/>
    <touch name="robot/touch_8" site="robot/touch_8"/>
    <touch name="robot/touch_9" site="robot/touch_9"/>
    <touch name="robot/touch_10" site="robot/touch_10"/>
    <touch name="robot/touch_11" site="robot/touch_11"/>
    <touch name="robot/touch_12" site="robot/touch_12"/>
    <touch name="robot/touch_13" site="robot/touch_13"/>
    <touch name="robot/touch_14" site="robot/touch_14"/>
    <touch name="robot/touch_15" site="robot/touch_15"/>
    <touch name="robot/touch_16" site="robot/touch_16"/>
    <touch name="robot/touch_17" site="robot/touch_17"/>
    <touch name="robot/touch_18" site="robot/touch_18"/>
    <touch name="robot/touch_19" site="robot/touch_19"/>
    <touch name="robot/touch_20" site="robot/touch_20"/>
    <touch name="robot/touch_21" site="robot/touch_21"/>
    <touch name="robot/touch_22" site="robot/touch_22"/>
    <touch name="robot/touch_23" site="robot/touch_23"/>
    <touch name="robot/touch_24" site="robot/touch_24"/>
    <touch name="robot/touch_25" site="robot/touch_25"/>
    <touch name="robot/touch_26" site="robot/touch_26"/>
    <touch name="robot/touch_27" site="robot/touch_27"/>
    <touch name="robot/touch_28" site="robot/touch_28"/>
    <touch name="robot/touch_29" site="robot/touch_29"/>
    <touch name="robot/touch_30" site="robot/touch_30"/>
    <touch name="robot/touch_31" site="robot/touch_31"/>
    <touch name="robot/touch_32" site="robot/touch_32"/>
    <touch name="robot/touch_33" site="robot/touch_33"/>
    <touch name="robot/touch_34" site="robot/touch_34"/>
    <touch name="robot/touch_35" site="robot/touch_35"/>
    <touch name="robot/touch_36" site="robot/touch_36"/>
    <touch name="robot/touch_37" site="robot/touch_37"/>
    <touch name="robot/touch_38" site="robot/touch_38"/>
    <touch name="robot/touch_39" site="robot/touch_39"/>
    <touch name="robot/touch_40" site="robot/touch_40"/>
    <touch name="robot/touch_41" site="robot/touch_41"/>
    <touch name="robot/touch_42" site="robot/touch_42"/>
    <touch name="robot/touch_43" site="robot/touch_43"/>
    <touch name="robot/touch_44" site="robot/touch_44"/>
    <touch name="robot/touch_45" site="robot/touch_45"/>
    <touch name="robot/touch_46" site="robot/touch_46"/>
    <touch name="robot/touch_47" site="robot/touch_47"/>
    <touch name="robot/touch_48" site="robot/touch_48"/>
    <touch name="robot/touch_49" site="robot/touch_49"/>
    <touch name="robot/touch_50" site="robot/touch_50"/>
    <touch name="robot/touch_51" site="robot/touch_51"/>
    <touch name="robot/touch_52" site="robot/touch_52"/>
    <touch name="robot/touch_53" site="robot/touch_53"/>
    <touch name="robot/touch_54" site="robot/touch_54"/>
    <touch name="robot/touch_55" site="robot/touch_55"/>
    <touch name="robot/touch_56" site="robot/touch_56"/>
    <touch name="robot/touch_57" site="robot/touch_57"/>
    <touch name="robot/touch_58" site="robot/touch_58"/>
    <touch name="robot/touch_59" site="robot/touch_59"/>
    <touch name="robot/touch_60" site="robot/touch_60"/>
    <touch name="robot/touch_61" site="robot/touch_61"/>
    <touch name="robot/touch_62" site="robot/touch_62"/>
    <touch name="robot/touch_63" site="robot/touch_63"/>
    <touch name="robot/touch_64" site="robot/touch_64"/>
    <touch name="robot/touch_65" site="robot/touch_65"/>
    <touch name="robot/touch_66" site="robot/touch_66"/>
    <touch name="robot/touch_back_right" site="robot/touch_back_right"/>
    <touch name="robot/touch_back_left" site="robot/touch_back_left"/>
  </sensor>
  <custom>
    <numeric name="start_0" data="0 0 90"/>
    <numeric name="start_1" data="-1.2 -1.2 45"/>
    <numeric name="start_2" data="1.2 1.2 -135"/>
  </custom>
</mujoco>

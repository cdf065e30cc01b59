<!--
  antnav robot (MODEL R2, R5): a disc of radius r = 1 u on two driven wheels and a rear caster.
  Lengths in metres at the scale of MODEL R1 (1 u = 0.1 m, antnav/world/scale.py): r = 0.1 m.
  The body frame sits on the floor at the disc centre, heading along +x. The wheel axle passes
  through the centre, so the robot turns on the spot like the paper's kinematic robot.

  Every robot geom is in geom group 3, which the sensor rays mask out (antnav/world/sensors.py);
  the rays also exclude the chassis body. The wheels (r = 0.03 m, axle at z = 0.03 m) reach above
  the sensor plane (z = 0.05 m): rays cast from the centre would hit them without the mask. The 67 sensor positions are not geoms: they are the
  bearings theta_i = -90 + i*180/66 degrees on the rim at the height of the site "sensor_plane".
  Collision bits are set by antnav/world/assembly.py from each geom's role.

  Sensors (MODEL R3, R5), for MuJoCo users (antnav's runs cast the same rays in one call,
  antnav/world/sensors.py, and compile this model with the sensor stage disabled):
  - rim_i / range_i: a site on the rim at bearing theta_i, sensor plane height, its +z axis
    pointing outward, and a rangefinder on it: the distance d_i from the rim (m). The cutoff is
    the sensor range R (0.8 m = 8 u here; antnav/world/assembly.py sets it from the world
    config). A rangefinder ignores the geoms of its site's body (disc, caster); the wheels lie
    inside the rim, behind every outward ray.
  - touch_i / touch_K: touch sensors (sum of contact normal forces, N). touch_i is a box zone
    just outside the rim whose angular extent seen from the centre is theta_i +- 90/66 degrees,
    so a contact force whose ray (contact point along the normal, outward) crosses it has the
    bearing nearest theta_i; touch_back_right and touch_back_left (x <= 0, y <= 0 / y >= 0)
    catch the bearings behind +-90 degrees, which MODEL R5 gives to positions 0 and 66.
-->
<mujoco model="robot">
  <default>
    <default class="robot">
      <geom group="3" rgba="0.15 0.6 0.2 1" friction="1 0.005 0.0001"/>
      <default class="wheel">
        <geom type="cylinder" size="0.03 0.008" zaxis="0 1 0" rgba="0.1 0.1 0.1 1" mass="0.02"/>
        <joint type="hinge" axis="0 1 0" damping="0.0005" armature="0.0001"/>
      </default>
      <default class="caster">
        <geom type="sphere" size="0.01" condim="1" priority="1" rgba="0.3 0.3 0.3 1"/>
      </default>
      <!-- Sites have no mass: the sensors leave the physics unchanged. -->
      <default class="rangefinder">
        <site type="sphere" size="0.003" group="4" rgba="1 0.5 0 1"/>
      </default>
      <default class="touch">
        <site type="box" size="0.01 0.00238044390895848 0.03" group="5" rgba="1 0 0 0.2"/>
      </default>
      <default class="touch_back">
        <site type="box" size="0.075 0.075 0.03" group="5" rgba="1 0 0 0.1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="chassis" childclass="robot">
      <!-- Low, slightly rear centre of mass: the robot rests on the wheels and the caster. -->
      <inertial pos="-0.015 0 0.035" mass="0.4" diaginertia="0.0011 0.0011 0.002"/>
      <geom name="disc" type="cylinder" size="0.1 0.02" pos="0 0 0.05"/>
      <geom name="caster" class="caster" pos="-0.07 0 0.01"/>
      <site name="sensor_plane" pos="0 0 0.05" size="0.005" group="3"/>
      <site name="heading" pos="0.09 0 0.071" size="0.008" rgba="1 1 1 1" group="3"/>
      <!-- The 67 rangefinder sites (MODEL R3): theta_i = -90 + i*180/66 degrees. -->
      <site name="rim_0" class="rangefinder" pos="6.12323399573677e-18 -0.1 0.05" zaxis="6.12323399573677e-17 -1 0"/>
      <site name="rim_1" class="rangefinder" pos="0.00475819158237424 -0.0998867339183008 0.05" zaxis="0.0475819158237424 -0.998867339183008 0"/>
      <site name="rim_2" class="rangefinder" pos="0.00950560433041826 -0.0995471922573085 0.05" zaxis="0.0950560433041826 -0.995471922573085 0"/>
      <site name="rim_3" class="rangefinder" pos="0.0142314838273285 -0.0989821441880933 0.05" zaxis="0.142314838273285 -0.989821441880933 0"/>
      <site name="rim_4" class="rangefinder" pos="0.018925124436041 -0.0981928697262707 0.05" zaxis="0.18925124436041 -0.981928697262707 0"/>
      <site name="rim_5" class="rangefinder" pos="0.0235758935509427 -0.0971811568323542 0.05" zaxis="0.235758935509427 -0.971811568323542 0"/>
      <site name="rim_6" class="rangefinder" pos="0.028173255684143 -0.0959492973614497 0.05" zaxis="0.28173255684143 -0.959492973614497 0"/>
      <site name="rim_7" class="rangefinder" pos="0.0327067963317422 -0.0945000818714669 0.05" zaxis="0.327067963317422 -0.945000818714668 0"/>
      <site name="rim_8" class="rangefinder" pos="0.0371662455660328 -0.0928367933016073 0.05" zaxis="0.371662455660328 -0.928367933016073 0"/>
      <site name="rim_9" class="rangefinder" pos="0.0415415013001886 -0.0909631995354518 0.05" zaxis="0.415415013001886 -0.909631995354518 0"/>
      <site name="rim_10" class="rangefinder" pos="0.045822652172741 -0.0888835448654924 0.05" zaxis="0.45822652172741 -0.888835448654923 0"/>
      <site name="rim_11" class="rangefinder" pos="0.05 -0.0866025403784439 0.05" zaxis="0.5 -0.866025403784439 0"/>
      <site name="rim_12" class="rangefinder" pos="0.0540640817455598 -0.0841253532831181 0.05" zaxis="0.540640817455598 -0.841253532831181 0"/>
      <site name="rim_13" class="rangefinder" pos="0.0580056909571198 -0.0814575952050336 0.05" zaxis="0.580056909571198 -0.814575952050336 0"/>
      <site name="rim_14" class="rangefinder" pos="0.0618158986220605 -0.0786053094742788 0.05" zaxis="0.618158986220605 -0.786053094742788 0"/>
      <site name="rim_15" class="rangefinder" pos="0.0654860733945285 -0.0755749574354258 0.05" zaxis="0.654860733945285 -0.755749574354258 0"/>
      <site name="rim_16" class="rangefinder" pos="0.0690079011482112 -0.072373403810507 0.05" zaxis="0.690079011482112 -0.72373403810507 0"/>
      <site name="rim_17" class="rangefinder" pos="0.072373403810507 -0.0690079011482112 0.05" zaxis="0.72373403810507 -0.690079011482112 0"/>
      <site name="rim_18" class="rangefinder" pos="0.0755749574354258 -0.0654860733945285 0.05" zaxis="0.755749574354258 -0.654860733945285 0"/>
      <site name="rim_19" class="rangefinder" pos="0.0786053094742788 -0.0618158986220605 0.05" zaxis="0.786053094742788 -0.618158986220605 0"/>
      <site name="rim_20" class="rangefinder" pos="0.0814575952050336 -0.0580056909571198 0.05" zaxis="0.814575952050336 -0.580056909571198 0"/>
      <site name="rim_21" class="rangefinder" pos="0.0841253532831181 -0.0540640817455598 0.05" zaxis="0.841253532831181 -0.540640817455598 0"/>
      <site name="rim_22" class="rangefinder" pos="0.0866025403784439 -0.05 0.05" zaxis="0.866025403784439 -0.5 0"/>
      <site name="rim_23" class="rangefinder" pos="0.0888835448654924 -0.045822652172741 0.05" zaxis="0.888835448654923 -0.45822652172741 0"/>
      <site name="rim_24" class="rangefinder" pos="0.0909631995354518 -0.0415415013001886 0.05" zaxis="0.909631995354518 -0.415415013001886 0"/>
      <site name="rim_25" class="rangefinder" pos="0.0928367933016073 -0.0371662455660327 0.05" zaxis="0.928367933016073 -0.371662455660327 0"/>
      <site name="rim_26" class="rangefinder" pos="0.0945000818714669 -0.0327067963317422 0.05" zaxis="0.945000818714668 -0.327067963317422 0"/>
      <site name="rim_27" class="rangefinder" pos="0.0959492973614497 -0.028173255684143 0.05" zaxis="0.959492973614497 -0.28173255684143 0"/>
      <site name="rim_28" class="rangefinder" pos="0.0971811568323542 -0.0235758935509427 0.05" zaxis="0.971811568323542 -0.235758935509427 0"/>
      <site name="rim_29" class="rangefinder" pos="0.0981928697262707 -0.018925124436041 0.05" zaxis="0.981928697262707 -0.18925124436041 0"/>
      <site name="rim_30" class="rangefinder" pos="0.0989821441880933 -0.0142314838273285 0.05" zaxis="0.989821441880933 -0.142314838273285 0"/>
      <site name="rim_31" class="rangefinder" pos="0.0995471922573085 -0.00950560433041826 0.05" zaxis="0.995471922573085 -0.0950560433041826 0"/>
      <site name="rim_32" class="rangefinder" pos="0.0998867339183008 -0.00475819158237424 0.05" zaxis="0.998867339183008 -0.0475819158237424 0"/>
      <site name="rim_33" class="rangefinder" pos="0.1 0 0.05" zaxis="1 0 0"/>
      <site name="rim_34" class="rangefinder" pos="0.0998867339183008 0.00475819158237424 0.05" zaxis="0.998867339183008 0.0475819158237424 0"/>
      <site name="rim_35" class="rangefinder" pos="0.0995471922573085 0.00950560433041826 0.05" zaxis="0.995471922573085 0.0950560433041826 0"/>
      <site name="rim_36" class="rangefinder" pos="0.0989821441880933 0.0142314838273285 0.05" zaxis="0.989821441880933 0.142314838273285 0"/>
      <site name="rim_37" class="rangefinder" pos="0.0981928697262707 0.018925124436041 0.05" zaxis="0.981928697262707 0.18925124436041 0"/>
      <site name="rim_38" class="rangefinder" pos="0.0971811568323542 0.0235758935509427 0.05" zaxis="0.971811568323542 0.235758935509427 0"/>
      <site name="rim_39" class="rangefinder" pos="0.0959492973614497 0.028173255684143 0.05" zaxis="0.959492973614497 0.28173255684143 0"/>
      <site name="rim_40" class="rangefinder" pos="0.0945000818714669 0.0327067963317422 0.05" zaxis="0.945000818714668 0.327067963317422 0"/>
      <site name="rim_41" class="rangefinder" pos="0.0928367933016073 0.0371662455660327 0.05" zaxis="0.928367933016073 0.371662455660327 0"/>
      <site name="rim_42" class="rangefinder" pos="0.0909631995354518 0.0415415013001886 0.05" zaxis="0.909631995354518 0.415415013001886 0"/>
      <site name="rim_43" class="rangefinder" pos="0.0888835448654924 0.045822652172741 0.05" zaxis="0.888835448654923 0.45822652172741 0"/>
      <site name="rim_44" class="rangefinder" pos="0.0866025403784439 0.05 0.05" zaxis="0.866025403784439 0.5 0"/>
      <site name="rim_45" class="rangefinder" pos="0.0841253532831181 0.0540640817455598 0.05" zaxis="0.841253532831181 0.540640817455598 0"/>
      <site name="rim_46" class="rangefinder" pos="0.0814575952050336 0.0580056909571198 0.05" zaxis="0.814575952050336 0.580056909571198 0"/>
      <site name="rim_47" class="rangefinder" pos="0.0786053094742787 0.0618158986220605 0.05" zaxis="0.786053094742787 0.618158986220605 0"/>
      <site name="rim_48" class="rangefinder" pos="0.0755749574354258 0.0654860733945285 0.05" zaxis="0.755749574354258 0.654860733945285 0"/>
      <site name="rim_49" class="rangefinder" pos="0.072373403810507 0.0690079011482112 0.05" zaxis="0.72373403810507 0.690079011482112 0"/>
      <site name="rim_50" class="rangefinder" pos="0.0690079011482112 0.072373403810507 0.05" zaxis="0.690079011482112 0.72373403810507 0"/>
      <site name="rim_51" class="rangefinder" pos="0.0654860733945285 0.0755749574354258 0.05" zaxis="0.654860733945285 0.755749574354258 0"/>
      <site name="rim_52" class="rangefinder" pos="0.0618158986220605 0.0786053094742787 0.05" zaxis="0.618158986220605 0.786053094742787 0"/>
      <site name="rim_53" class="rangefinder" pos="0.0580056909571198 0.0814575952050336 0.05" zaxis="0.580056909571198 0.814575952050336 0"/>
      <site name="rim_54" class="rangefinder" pos="0.0540640817455597 0.0841253532831181 0.05" zaxis="0.540640817455597 0.841253532831181 0"/>
      <site name="rim_55" class="rangefinder" pos="0.05 0.0866025403784439 0.05" zaxis="0.5 0.866025403784439 0"/>
      <site name="rim_56" class="rangefinder" pos="0.045822652172741 0.0888835448654924 0.05" zaxis="0.45822652172741 0.888835448654923 0"/>
      <site name="rim_57" class="rangefinder" pos="0.0415415013001886 0.0909631995354518 0.05" zaxis="0.415415013001886 0.909631995354518 0"/>
      <site name="rim_58" class="rangefinder" pos="0.0371662455660328 0.0928367933016073 0.05" zaxis="0.371662455660328 0.928367933016073 0"/>
      <site name="rim_59" class="rangefinder" pos="0.0327067963317422 0.0945000818714669 0.05" zaxis="0.327067963317422 0.945000818714668 0"/>
      <site name="rim_60" class="rangefinder" pos="0.028173255684143 0.0959492973614497 0.05" zaxis="0.28173255684143 0.959492973614497 0"/>
      <site name="rim_61" class="rangefinder" pos="0.0235758935509427 0.0971811568323542 0.05" zaxis="0.235758935509427 0.971811568323542 0"/>
      <site name="rim_62" class="rangefinder" pos="0.018925124436041 0.0981928697262707 0.05" zaxis="0.18925124436041 0.981928697262707 0"/>
      <site name="rim_63" class="rangefinder" pos="0.0142314838273285 0.0989821441880933 0.05" zaxis="0.142314838273285 0.989821441880933 0"/>
      <site name="rim_64" class="rangefinder" pos="0.00950560433041828 0.0995471922573085 0.05" zaxis="0.0950560433041828 0.995471922573085 0"/>
      <site name="rim_65" class="rangefinder" pos="0.00475819158237422 0.0998867339183008 0.05" zaxis="0.0475819158237422 0.998867339183008 0"/>
      <site name="rim_66" class="rangefinder" pos="6.12323399573677e-18 0.1 0.05" zaxis="6.12323399573677e-17 1 0"/>
      <!-- The touch zones (MODEL R5): 67 sectors of the rim, then the back half. -->
      <site name="touch_0" class="touch" pos="6.73555739531044e-18 -0.11 0.05" xyaxes="6.12323399573677e-17 -1 0 1 6.12323399573677e-17 0"/>
      <site name="touch_1" class="touch" pos="0.00523401074061166 -0.109875407310131 0.05" xyaxes="0.0475819158237424 -0.998867339183008 0 0.998867339183008 0.0475819158237424 0"/>
      <site name="touch_2" class="touch" pos="0.0104561647634601 -0.109501911483039 0.05" xyaxes="0.0950560433041826 -0.995471922573085 0 0.995471922573085 0.0950560433041826 0"/>
      <site name="touch_3" class="touch" pos="0.0156546322100614 -0.108880358606903 0.05" xyaxes="0.142314838273285 -0.989821441880933 0 0.989821441880933 0.142314838273285 0"/>
      <site name="touch_4" class="touch" pos="0.0208176368796451 -0.108012156698898 0.05" xyaxes="0.18925124436041 -0.981928697262707 0 0.981928697262707 0.18925124436041 0"/>
      <site name="touch_5" class="touch" pos="0.025933482906037 -0.10689927251559 0.05" xyaxes="0.235758935509427 -0.971811568323542 0 0.971811568323542 0.235758935509427 0"/>
      <site name="touch_6" class="touch" pos="0.0309905812525573 -0.105544227097595 0.05" xyaxes="0.28173255684143 -0.959492973614497 0 0.959492973614497 0.28173255684143 0"/>
      <site name="touch_7" class="touch" pos="0.0359774759649164 -0.103950090058614 0.05" xyaxes="0.327067963317422 -0.945000818714668 0 0.945000818714668 0.327067963317422 0"/>
      <site name="touch_8" class="touch" pos="0.040882870122636 -0.102120472631768 0.05" xyaxes="0.371662455660328 -0.928367933016073 0 0.928367933016073 0.371662455660328 0"/>
      <site name="touch_9" class="touch" pos="0.0456956514302075 -0.100059519488997 0.05" xyaxes="0.415415013001886 -0.909631995354518 0 0.909631995354518 0.415415013001886 0"/>
      <site name="touch_10" class="touch" pos="0.0504049173900152 -0.0977718993520416 0.05" xyaxes="0.45822652172741 -0.888835448654923 0 0.888835448654923 0.45822652172741 0"/>
      <site name="touch_11" class="touch" pos="0.055 -0.0952627944162883 0.05" xyaxes="0.5 -0.866025403784439 0 0.866025403784439 0.5 0"/>
      <site name="touch_12" class="touch" pos="0.0594704899201157 -0.0925378886114299 0.05" xyaxes="0.540640817455598 -0.841253532831181 0 0.841253532831181 0.540640817455598 0"/>
      <site name="touch_13" class="touch" pos="0.0638062600528318 -0.0896033547255369 0.05" xyaxes="0.580056909571198 -0.814575952050336 0 0.814575952050336 0.580056909571198 0"/>
      <site name="touch_14" class="touch" pos="0.0679974884842666 -0.0864658404217066 0.05" xyaxes="0.618158986220605 -0.786053094742788 0 0.786053094742788 0.618158986220605 0"/>
      <site name="touch_15" class="touch" pos="0.0720346807339814 -0.0831324531789684 0.05" xyaxes="0.654860733945285 -0.755749574354258 0 0.755749574354258 0.654860733945285 0"/>
      <site name="touch_16" class="touch" pos="0.0759086912630323 -0.0796107441915577 0.05" xyaxes="0.690079011482112 -0.72373403810507 0 0.72373403810507 0.690079011482112 0"/>
      <site name="touch_17" class="touch" pos="0.0796107441915577 -0.0759086912630323 0.05" xyaxes="0.72373403810507 -0.690079011482112 0 0.690079011482112 0.72373403810507 0"/>
      <site name="touch_18" class="touch" pos="0.0831324531789684 -0.0720346807339814 0.05" xyaxes="0.755749574354258 -0.654860733945285 0 0.654860733945285 0.755749574354258 0"/>
      <site name="touch_19" class="touch" pos="0.0864658404217066 -0.0679974884842666 0.05" xyaxes="0.786053094742788 -0.618158986220605 0 0.618158986220605 0.786053094742788 0"/>
      <site name="touch_20" class="touch" pos="0.0896033547255369 -0.0638062600528318 0.05" xyaxes="0.814575952050336 -0.580056909571198 0 0.580056909571198 0.814575952050336 0"/>
      <site name="touch_21" class="touch" pos="0.0925378886114299 -0.0594704899201157 0.05" xyaxes="0.841253532831181 -0.540640817455598 0 0.540640817455598 0.841253532831181 0"/>
      <site name="touch_22" class="touch" pos="0.0952627944162883 -0.055 0.05" xyaxes="0.866025403784439 -0.5 0 0.5 0.866025403784439 0"/>
      <site name="touch_23" class="touch" pos="0.0977718993520416 -0.0504049173900151 0.05" xyaxes="0.888835448654923 -0.45822652172741 0 0.45822652172741 0.888835448654923 0"/>
      <site name="touch_24" class="touch" pos="0.100059519488997 -0.0456956514302075 0.05" xyaxes="0.909631995354518 -0.415415013001886 0 0.415415013001886 0.909631995354518 0"/>
      <site name="touch_25" class="touch" pos="0.102120472631768 -0.040882870122636 0.05" xyaxes="0.928367933016073 -0.371662455660327 0 0.371662455660327 0.928367933016073 0"/>
      <site name="touch_26" class="touch" pos="0.103950090058614 -0.0359774759649164 0.05" xyaxes="0.945000818714668 -0.327067963317422 0 0.327067963317422 0.945000818714668 0"/>
      <site name="touch_27" class="touch" pos="0.105544227097595 -0.0309905812525573 0.05" xyaxes="0.959492973614497 -0.28173255684143 0 0.28173255684143 0.959492973614497 0"/>
      <site name="touch_28" class="touch" pos="0.10689927251559 -0.025933482906037 0.05" xyaxes="0.971811568323542 -0.235758935509427 0 0.235758935509427 0.971811568323542 0"/>
      <site name="touch_29" class="touch" pos="0.108012156698898 -0.0208176368796451 0.05" xyaxes="0.981928697262707 -0.18925124436041 0 0.18925124436041 0.981928697262707 0"/>
      <site name="touch_30" class="touch" pos="0.108880358606903 -0.0156546322100614 0.05" xyaxes="0.989821441880933 -0.142314838273285 0 0.142314838273285 0.989821441880933 0"/>
      <site name="touch_31" class="touch" pos="0.109501911483039 -0.0104561647634601 0.05" xyaxes="0.995471922573085 -0.0950560433041826 0 0.0950560433041826 0.995471922573085 0"/>
      <site name="touch_32" class="touch" pos="0.109875407310131 -0.00523401074061166 0.05" xyaxes="0.998867339183008 -0.0475819158237424 0 0.0475819158237424 0.998867339183008 0"/>
      <site name="touch_33" class="touch" pos="0.11 0 0.05" xyaxes="1 0 0 -0 1 0"/>
      <site name="touch_34" class="touch" pos="0.109875407310131 0.00523401074061166 0.05" xyaxes="0.998867339183008 0.0475819158237424 0 -0.0475819158237424 0.998867339183008 0"/>
      <site name="touch_35" class="touch" pos="0.109501911483039 0.0104561647634601 0.05" xyaxes="0.995471922573085 0.0950560433041826 0 -0.0950560433041826 0.995471922573085 0"/>
      <site name="touch_36" class="touch" pos="0.108880358606903 0.0156546322100614 0.05" xyaxes="0.989821441880933 0.142314838273285 0 -0.142314838273285 0.989821441880933 0"/>
      <site name="touch_37" class="touch" pos="0.108012156698898 0.0208176368796451 0.05" xyaxes="0.981928697262707 0.18925124436041 0 -0.18925124436041 0.981928697262707 0"/>
      <site name="touch_38" class="touch" pos="0.10689927251559 0.025933482906037 0.05" xyaxes="0.971811568323542 0.235758935509427 0 -0.235758935509427 0.971811568323542 0"/>
      <site name="touch_39" class="touch" pos="0.105544227097595 0.0309905812525573 0.05" xyaxes="0.959492973614497 0.28173255684143 0 -0.28173255684143 0.959492973614497 0"/>
      <site name="touch_40" class="touch" pos="0.103950090058614 0.0359774759649164 0.05" xyaxes="0.945000818714668 0.327067963317422 0 -0.327067963317422 0.945000818714668 0"/>
      <site name="touch_41" class="touch" pos="0.102120472631768 0.040882870122636 0.05" xyaxes="0.928367933016073 0.371662455660327 0 -0.371662455660327 0.928367933016073 0"/>
      <site name="touch_42" class="touch" pos="0.100059519488997 0.0456956514302075 0.05" xyaxes="0.909631995354518 0.415415013001886 0 -0.415415013001886 0.909631995354518 0"/>
      <site name="touch_43" class="touch" pos="0.0977718993520416 0.0504049173900151 0.05" xyaxes="0.888835448654923 0.45822652172741 0 -0.45822652172741 0.888835448654923 0"/>
      <site name="touch_44" class="touch" pos="0.0952627944162883 0.055 0.05" xyaxes="0.866025403784439 0.5 0 -0.5 0.866025403784439 0"/>
      <site name="touch_45" class="touch" pos="0.0925378886114299 0.0594704899201157 0.05" xyaxes="0.841253532831181 0.540640817455598 0 -0.540640817455598 0.841253532831181 0"/>
      <site name="touch_46" class="touch" pos="0.0896033547255369 0.0638062600528318 0.05" xyaxes="0.814575952050336 0.580056909571198 0 -0.580056909571198 0.814575952050336 0"/>
      <site name="touch_47" class="touch" pos="0.0864658404217066 0.0679974884842666 0.05" xyaxes="0.786053094742787 0.618158986220605 0 -0.618158986220605 0.786053094742787 0"/>
      <site name="touch_48" class="touch" pos="0.0831324531789684 0.0720346807339814 0.05" xyaxes="0.755749574354258 0.654860733945285 0 -0.654860733945285 0.755749574354258 0"/>
      <site name="touch_49" class="touch" pos="0.0796107441915577 0.0759086912630323 0.05" xyaxes="0.72373403810507 0.690079011482112 0 -0.690079011482112 0.72373403810507 0"/>
      <site name="touch_50" class="touch" pos="0.0759086912630323 0.0796107441915577 0.05" xyaxes="0.690079011482112 0.72373403810507 0 -0.72373403810507 0.690079011482112 0"/>
      <site name="touch_51" class="touch" pos="0.0720346807339814 0.0831324531789684 0.05" xyaxes="0.654860733945285 0.755749574354258 0 -0.755749574354258 0.654860733945285 0"/>
      <site name="touch_52" class="touch" pos="0.0679974884842666 0.0864658404217066 0.05" xyaxes="0.618158986220605 0.786053094742787 0 -0.786053094742787 0.618158986220605 0"/>
      <site name="touch_53" class="touch" pos="0.0638062600528318 0.0896033547255369 0.05" xyaxes="0.580056909571198 0.814575952050336 0 -0.814575952050336 0.580056909571198 0"/>
      <site name="touch_54" class="touch" pos="0.0594704899201157 0.0925378886114299 0.05" xyaxes="0.540640817455597 0.841253532831181 0 -0.841253532831181 0.540640817455597 0"/>
      <site name="touch_55" class="touch" pos="0.055 0.0952627944162883 0.05" xyaxes="0.5 0.866025403784439 0 -0.866025403784439 0.5 0"/>
      <site name="touch_56" class="touch" pos="0.0504049173900152 0.0977718993520416 0.05" xyaxes="0.45822652172741 0.888835448654923 0 -0.888835448654923 0.45822652172741 0"/>
      <site name="touch_57" class="touch" pos="0.0456956514302075 0.100059519488997 0.05" xyaxes="0.415415013001886 0.909631995354518 0 -0.909631995354518 0.415415013001886 0"/>
      <site name="touch_58" class="touch" pos="0.040882870122636 0.102120472631768 0.05" xyaxes="0.371662455660328 0.928367933016073 0 -0.928367933016073 0.371662455660328 0"/>
      <site name="touch_59" class="touch" pos="0.0359774759649164 0.103950090058614 0.05" xyaxes="0.327067963317422 0.945000818714668 0 -0.945000818714668 0.327067963317422 0"/>
      <site name="touch_60" class="touch" pos="0.0309905812525573 0.105544227097595 0.05" xyaxes="0.28173255684143 0.959492973614497 0 -0.959492973614497 0.28173255684143 0"/>
      <site name="touch_61" class="touch" pos="0.025933482906037 0.10689927251559 0.05" xyaxes="0.235758935509427 0.971811568323542 0 -0.971811568323542 0.235758935509427 0"/>
      <site name="touch_62" class="touch" pos="0.0208176368796451 0.108012156698898 0.05" xyaxes="0.18925124436041 0.981928697262707 0 -0.981928697262707 0.18925124436041 0"/>
      <site name="touch_63" class="touch" pos="0.0156546322100614 0.108880358606903 0.05" xyaxes="0.142314838273285 0.989821441880933 0 -0.989821441880933 0.142314838273285 0"/>
      <site name="touch_64" class="touch" pos="0.0104561647634601 0.109501911483039 0.05" xyaxes="0.0950560433041828 0.995471922573085 0 -0.995471922573085 0.0950560433041828 0"/>
      <site name="touch_65" class="touch" pos="0.00523401074061164 0.109875407310131 0.05" xyaxes="0.0475819158237422 0.998867339183008 0 -0.998867339183008 0.0475819158237422 0"/>
      <site name="touch_66" class="touch" pos="6.73555739531044e-18 0.11 0.05" xyaxes="6.12323399573677e-17 1 0 -1 6.12323399573677e-17 0"/>
      <site name="touch_back_right" class="touch_back" pos="-0.075 -0.075 0.05"/>
      <site name="touch_back_left" class="touch_back" pos="-0.075 0.075 0.05"/>
      <body name="left_wheel" pos="0 0.075 0.03">
        <joint name="left_wheel" class="wheel"/>
        <geom name="left_wheel" class="wheel"/>
      </body>
      <body name="right_wheel" pos="0 -0.075 0.03">
        <joint name="right_wheel" class="wheel"/>
        <geom name="right_wheel" class="wheel"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- Wheel angular velocity servos (rad/s) for the dynamic drive (MODEL R6). -->
    <velocity name="left_wheel" joint="left_wheel" kv="0.05" ctrlrange="-40 40" forcerange="-0.2 0.2"/>
    <velocity name="right_wheel" joint="right_wheel" kv="0.05" ctrlrange="-40 40" forcerange="-0.2 0.2"/>
  </actuator>

  <sensor>
    <rangefinder name="range_0" site="rim_0" cutoff="0.8"/>
    <rangefinder name="range_1" site="rim_1" cutoff="0.8"/>
    <rangefinder name="range_2" site="rim_2" cutoff="0.8"/>
    <rangefinder name="range_3" site="rim_3" cutoff="0.8"/>
    <rangefinder name="range_4" site="rim_4" cutoff="0.8"/>
    <rangefinder name="range_5" site="rim_5" cutoff="0.8"/>
    <rangefinder name="range_6" site="rim_6" cutoff="0.8"/>
    <rangefinder name="range_7" site="rim_7" cutoff="0.8"/>
    <rangefinder name="range_8" site="rim_8" cutoff="0.8"/>
    <rangefinder name="range_9" site="rim_9" cutoff="0.8"/>
    <rangefinder name="range_10" site="rim_10" cutoff="0.8"/>
    <rangefinder name="range_11" site="rim_11" cutoff="0.8"/>
    <rangefinder name="range_12" site="rim_12" cutoff="0.8"/>
    <rangefinder name="range_13" site="rim_13" cutoff="0.8"/>
    <rangefinder name="range_14" site="rim_14" cutoff="0.8"/>
    <rangefinder name="range_15" site="rim_15" cutoff="0.8"/>
    <rangefinder name="range_16" site="rim_16" cutoff="0.8"/>
    <rangefinder name="range_17" site="rim_17" cutoff="0.8"/>
    <rangefinder name="range_18" site="rim_18" cutoff="0.8"/>
    <rangefinder name="range_19" site="rim_19" cutoff="0.8"/>
    <rangefinder name="range_20" site="rim_20" cutoff="0.8"/>
    <rangefinder name="range_21" site="rim_21" cutoff="0.8"/>
    <rangefinder name="range_22" site="rim_22" cutoff="0.8"/>
    <rangefinder name="range_23" site="rim_23" cutoff="0.8"/>
    <rangefinder name="range_24" site="rim_24" cutoff="0.8"/>
    <rangefinder name="range_25" site="rim_25" cutoff="0.8"/>
    <rangefinder name="range_26" site="rim_26" cutoff="0.8"/>
    <rangefinder name="range_27" site="rim_27" cutoff="0.8"/>
    <rangefinder name="range_28" site="rim_28" cutoff="0.8"/>
    <rangefinder name="range_29" site="rim_29" cutoff="0.8"/>
    <rangefinder name="range_30" site="rim_30" cutoff="0.8"/>
    <rangefinder name="range_31" site="rim_31" cutoff="0.8"/>
    <rangefinder name="range_32" site="rim_32" cutoff="0.8"/>
    <rangefinder name="range_33" site="rim_33" cutoff="0.8"/>
    <rangefinder name="range_34" site="rim_34" cutoff="0.8"/>
    <rangefinder name="range_35" site="rim_35" cutoff="0.8"/>
    <rangefinder name="range_36" site="rim_36" cutoff="0.8"/>
    <rangefinder name="range_37" site="rim_37" cutoff="0.8"/>
    <rangefinder name="range_38" site="rim_38" cutoff="0.8"/>
    <rangefinder name="range_39" site="rim_39" cutoff="0.8"/>
    <rangefinder name="range_40" site="rim_40" cutoff="0.8"/>
    <rangefinder name="range_41" site="rim_41" cutoff="0.8"/>
    <rangefinder name="range_42" site="rim_42" cutoff="0.8"/>
    <rangefinder name="range_43" site="rim_43" cutoff="0.8"/>
    <rangefinder name="range_44" site="rim_44" cutoff="0.8"/>
    <rangefinder name="range_45" site="rim_45" cutoff="0.8"/>
    <rangefinder name="range_46" site="rim_46" cutoff="0.8"/>
    <rangefinder name="range_47" site="rim_47" cutoff="0.8"/>
    <rangefinder name="range_48" site="rim_48" cutoff="0.8"/>
    <rangefinder name="range_49" site="rim_49" cutoff="0.8"/>
    <rangefinder name="range_50" site="rim_50" cutoff="0.8"/>
    <rangefinder name="range_51" site="rim_51" cutoff="0.8"/>
    <rangefinder name="range_52" site="rim_52" cutoff="0.8"/>
    <rangefinder name="range_53" site="rim_53" cutoff="0.8"/>
    <rangefinder name="range_54" site="rim_54" cutoff="0.8"/>
    <rangefinder name="range_55" site="rim_55" cutoff="0.8"/>
    <rangefinder name="range_56" site="rim_56" cutoff="0.8"/>
    <rangefinder name="range_57" site="rim_57" cutoff="0.8"/>
    <rangefinder name="range_58" site="rim_58" cutoff="0.8"/>
    <rangefinder name="range_59" site="rim_59" cutoff="0.8"/>
    <rangefinder name="range_60" site="rim_60" cutoff="0.8"/>
    <rangefinder name="range_61" site="rim_61" cutoff="0.8"/>
    <rangefinder name="range_62" site="rim_62" cutoff="0.8"/>
    <rangefinder name="range_63" site="rim_63" cutoff="0.8"/>
    <rangefinder name="range_64" site="rim_64" cutoff="0.8"/>
    <rangefinder name="range_65" site="rim_65" cutoff="0.8"/>
    <rangefinder name="range_66" site="rim_66" cutoff="0.8"/>
    <touch name="touch_0" site="touch_0"/>
    <touch name="touch_1" site="touch_1"/>
    <touch name="touch_2" site="touch_2"/>
    <touch name="touch_3" site="touch_3"/>
    <touch name="touch_4" site="touch_4"/>
    <touch name="touch_5" site="touch_5"/>
    <touch name="touch_6" site="touch_6"/>
    <touch name="touch_7" site="touch_7"/>
    <touch name="touch_8" site="touch_8"/>
    <touch name="touch_9" site="touch_9"/>
    <touch name="touch_10" site="touch_10"/>
    <touch name="touch_11" site="touch_11"/>
    <touch name="touch_12" site="touch_12"/>
    <touch name="touch_13" site="touch_13"/>
    <touch name="touch_14" site="touch_14"/>
    <touch name="touch_15" site="touch_15"/>
    <touch name="touch_16" site="touch_16"/>
    <touch name="touch_17" site="touch_17"/>
    <touch name="touch_18" site="touch_18"/>
    <touch name="touch_19" site="touch_19"/>
    <touch name="touch_20" site="touch_20"/>
    <touch name="touch_21" site="touch_21"/>
    <touch name="touch_22" site="touch_22"/>
    <touch name="touch_23" site="touch_23"/>
    <touch name="touch_24" site="touch_24"/>
    <touch name="touch_25" site="touch_25"/>
    <touch name="touch_26" site="touch_26"/>
    <touch name="touch_27" site="touch_27"/>
    <touch name="touch_28" site="touch_28"/>
    <touch name="touch_29" site="touch_29"/>
    <touch name="touch_30" site="touch_30"/>
    <touch name="touch_31" site="touch_31"/>
    <touch name="touch_32" site="touch_32"/>
    <touch name="touch_33" site="touch_33"/>
    <touch name="touch_34" site="touch_34"/>
    <touch name="touch_35" site="touch_35"/>
    <touch name="touch_36" site="touch_36"/>
    <touch name="touch_37" site="touch_37"/>
    <touch name="touch_38" site="touch_38"/>
    <touch name="touch_39" site="touch_39"/>
    <touch name="touch_40" site="touch_40"/>
    <touch name="touch_41" site="touch_41"/>
    <touch name="touch_42" site="touch_42"/>
    <touch name="touch_43" site="touch_43"/>
    <touch name="touch_44" site="touch_44"/>
    <touch name="touch_45" site="touch_45"/>
    <touch name="touch_46" site="touch_46"/>
    <touch name="touch_47" site="touch_47"/>
    <touch name="touch_48" site="touch_48"/>
    <touch name="touch_49" site="touch_49"/>
    <touch name="touch_50" site="touch_50"/>
    <touch name="touch_51" site="touch_51"/>
    <touch name="touch_52" site="touch_52"/>
    <touch name="touch_53" site="touch_53"/>
    <touch name="touch_54" site="touch_54"/>
    <touch name="touch_55" site="touch_55"/>
    <touch name="touch_56" site="touch_56"/>
    <touch name="touch_57" site="touch_57"/>
    <touch name="touch_58" site="touch_58"/>
    <touch name="touch_59" site="touch_59"/>
    <touch name="touch_60" site="touch_60"/>
    <touch name="touch_61" site="touch_61"/>
    <touch name="touch_62" site="touch_62"/>
    <touch name="touch_63" site="touch_63"/>
    <touch name="touch_64" site="touch_64"/>
    <touch name="touch_65" site="touch_65"/>
    <touch name="touch_66" site="touch_66"/>
    <touch name="touch_back_right" site="touch_back_right"/>
    <touch name="touch_back_left" site="touch_back_left"/>
  </sensor>
</mujoco>

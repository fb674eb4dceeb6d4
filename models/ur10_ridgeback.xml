<!--
  UR10 (CB3) on a Clearpath Ridgeback with a Robotiq FT 300 and a foam-tipped tool: the MuJoCo
  2.2.2 twin of ur10_ridgeback.urdf (the controller's model). Kinematics, masses and inertias are
  the URDF's, which cites every number (docs/sources.md §0-§2); tests/sim/world_test.cc
  checks that both models give the same tool_tip and ft_sensor poses and Jacobians.

  Conventions:
  - Angles in radians; orientations as quaternions (w x y z) computed from the URDF rpy values
    (R = Rz(yaw) Ry(pitch) Rx(roll)), so no Euler-sequence ambiguity.
  - MuJoCo cylinders take (radius, HALF length); the URDF takes the full length.
  - Joint names equal the URDF's. Dof order: base_x, base_y, base_yaw, the six arm joints, then
    the passive foam slide (foam_joint) last, so dofs 0..8 are the controller's q.

  Collision filtering (a pair collides if contype1 & conaffinity2 or contype2 & conaffinity1):
  - robot geoms have conaffinity 0, so no two robot geoms ever collide (no self-collision to
    fight the servo);
  - chassis: contype 1, so it hits default obstacles (contype = conaffinity = 1) but not the floor
    (floor conaffinity 2): the base is driven by its joints, not by wheels;
  - arm, tool and foam: contype 3, so they hit obstacles and the floor;
  - floor: contype 1, conaffinity 2; obstacles added later keep the defaults (1, 1) and collide
    with everything.
  Robot geoms are in geom group 2 (still drawn by default) so that a lidar can leave the robot out
  of mj_ray with a geomgroup mask: the laser sits inside the chassis box.

  Friction: a contact takes the element-wise maximum of both geoms' friction, so a floor of 0.4
  gives mu = 0.4 only against objects whose own friction is <= 0.4 (give a barrel 0.4 or less).
-->
<mujoco model="ur10_ridgeback">
  <compiler angle="radian" autolimits="true"/>
  <!-- The timestep is overwritten by mm::sim::World from WorldConfig::timestep_s. Euler is
       MuJoCo's semi-implicit Euler, implicit in joint damping: the foam's, and the servo's
       derivative gain, which World installs as joint damping (see world.cc). -->
  <!-- cone="elliptic": isotropic Coulomb friction. MuJoCo's default pyramidal cone has four
       edges along each contact frame's tangent axes, so a sliding object meets up to sqrt(2)
       less friction along some directions than others: a barrel pushed across the floor (Fig.
       11) then drifts sideways toward the "easy" axes of its rim contacts (measured here: 1 m
       off the line over 3 m with the pyramidal cone, 3 cm with the elliptic one). -->
  <option timestep="0.002" integrator="Euler" cone="elliptic"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality offsamples="4"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.32 0.34 0.36" rgb2="0.26 0.28 0.3"
             width="512" height="512"/>
    <material name="floor" texture="grid" texrepeat="20 20" reflectance="0.05"/>
    <material name="ridgeback_yellow" rgba="0.95 0.75 0.1 1"/>
    <material name="ur_grey" rgba="0.7 0.72 0.75 1"/>
    <material name="ur_blue" rgba="0.2 0.45 0.8 1"/>
    <material name="black" rgba="0.1 0.1 0.1 1"/>
    <material name="foam" rgba="0.9 0.3 0.2 1"/>
  </asset>

  <default>
    <default class="robot">
      <geom group="2" contype="3" conaffinity="0"/>
      <default class="chassis">
        <geom contype="1" conaffinity="0"/>
      </default>
    </default>
  </default>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 6" dir="0.3 0.2 -1" diffuse="0.8 0.8 0.8"/>
    <!-- Floor at z = 0 (docs/sources.md §0). mu = 0.4 is the barrel default of docs/sources.md §0. -->
    <geom name="floor" type="plane" size="30 30 0.05" material="floor" contype="1"
          conaffinity="2" friction="0.4 0.005 0.0001"/>

    <!-- The planar base as in the URDF: massless base_x_link (slide x), base_y_link (slide y),
         then base_link (hinge yaw), the base frame on the floor under the Ridgeback centre.
         Separate bodies, not three joints in base_link, because MuJoCo's filterparent drops
         contacts between the world (which every static geom belongs to) and its direct
         children: the chassis would pass through fixed obstacles. -->
    <!-- MuJoCo needs a mass on every moving body: 1 g each, taken off the chassis (135 kg). -->
    <body name="base_x_link">
    <joint name="base_x_joint" type="slide" axis="1 0 0"/>
    <inertial pos="0 0 0" mass="0.001" diaginertia="1e-6 1e-6 1e-6"/>
    <body name="base_y_link">
    <joint name="base_y_joint" type="slide" axis="0 1 0"/>
    <inertial pos="0 0 0" mass="0.001" diaginertia="1e-6 1e-6 1e-6"/>
    <body name="base_link" childclass="robot">
      <joint name="base_yaw_joint" type="hinge" axis="0 0 1"/>
      <inertial pos="0.012 0.002 0.162" mass="134.998" diaginertia="8.0 11.3 17.4"/>
      <!-- Chassis 960 x 793 mm from 0.018 m (ground clearance) to the deck at 0.306 m. -->
      <geom name="chassis" class="chassis" type="box" pos="0 0 0.162" size="0.48 0.3965 0.144"
            material="ridgeback_yellow"/>
      <!-- Riser from the deck (0.306 m) to the arm mount (0.653 m). -->
      <geom name="riser" class="chassis" type="cylinder" pos="0.27 0.01 0.4795"
            size="0.08 0.1735" material="black"/>
      <camera name="side" mode="track" pos="0.8 -3.6 1.5" xyaxes="1 0 0 0 0.35 1"/>
      <camera name="overview" mode="track" pos="-2.6 -2.6 2.4" xyaxes="1 -1 0 0.45 0.45 1"/>

      <!-- Front laser (Hokuyo UST-10LX mount): 0.3932 m ahead of the chassis centre, 0.233 m
           above chassis_link, which is 0.026 m above the floor. Scans in the site's x-y plane. -->
      <body name="laser" pos="0.3932 0 0.259">
        <inertial pos="0 0 0" mass="0.13" diaginertia="8e-5 8e-5 5e-5"/>
        <geom name="laser" type="box" size="0.025 0.025 0.035" material="black"/>
        <site name="lidar" pos="0 0 0" size="0.01" rgba="1 0 0 1"/>
      </body>

      <!-- The UR DH "Base" frame at (0.27, 0.01, 0.653), no rotation (paper's kinematics). -->
      <body name="ur10_base_link" pos="0.27 0.01 0.653">
        <inertial pos="0 0 0" mass="4.0" diaginertia="0.00611 0.00611 0.01125"/>
        <geom name="ur10_base" type="cylinder" pos="0 0 0.019" size="0.075 0.019"
              material="ur_grey"/>

        <body name="shoulder_link" pos="0 0 0.1273">
          <joint name="shoulder_pan_joint" type="hinge" axis="0 0 1"
                 range="-6.283185307179586 6.283185307179586"/>
          <inertial pos="0 0 0" mass="7.778" diaginertia="0.03147 0.03147 0.02188"/>
          <geom name="shoulder" type="cylinder" size="0.075 0.089" material="ur_blue"/>

          <!-- rpy (pi/2, 0, 0) -->
          <body name="upper_arm_link" quat="0.7071067811865476 0.7071067811865475 0 0">
            <joint name="shoulder_lift_joint" type="hinge" axis="0 0 1"
                   range="-6.283185307179586 6.283185307179586"/>
            <!-- rpy (0, pi/2, 0): the cylinder's axis along the link -->
            <inertial pos="-0.306 0 0.175" quat="0.7071067811865476 0 0.7071067811865475 0"
                      mass="12.93" diaginertia="0.42175 0.42175 0.03637"/>
            <geom name="upper_arm" type="cylinder" pos="-0.306 0 0.175"
                  quat="0.7071067811865476 0 0.7071067811865475 0" size="0.06 0.306"
                  material="ur_grey"/>

            <body name="forearm_link" pos="-0.612 0 0">
              <joint name="elbow_joint" type="hinge" axis="0 0 1"
                     range="-3.141592653589793 3.141592653589793"/>
              <inertial pos="-0.28615 0 0.049042" quat="0.7071067811865476 0 0.7071067811865475 0"
                        mass="3.87" diaginertia="0.11107 0.11107 0.01088"/>
              <geom name="forearm" type="cylinder" pos="-0.28615 0 0.049042"
                    quat="0.7071067811865476 0 0.7071067811865475 0" size="0.05 0.28615"
                    material="ur_grey"/>

              <body name="wrist_1_link" pos="-0.5723 0 0.163941">
                <joint name="wrist_1_joint" type="hinge" axis="0 0 1"
                       range="-6.283185307179586 6.283185307179586"/>
                <inertial pos="0 0 0" mass="1.96" diaginertia="0.00511 0.00511 0.00551"/>
                <geom name="wrist_1" type="cylinder" size="0.045 0.06" material="ur_blue"/>

                <!-- rpy (pi/2, 0, 0) -->
                <body name="wrist_2_link" pos="0 -0.1157 0"
                      quat="0.7071067811865476 0.7071067811865475 0 0">
                  <joint name="wrist_2_joint" type="hinge" axis="0 0 1"
                         range="-6.283185307179586 6.283185307179586"/>
                  <inertial pos="0 0 0" mass="1.96" diaginertia="0.00408 0.00408 0.00551"/>
                  <geom name="wrist_2" type="cylinder" size="0.045 0.045" material="ur_blue"/>

                  <!-- rpy (pi/2, pi, pi) = rotation of -pi/2 about x -->
                  <body name="wrist_3_link" pos="0 0.0922 0"
                        quat="0.7071067811865476 -0.7071067811865476 0 0">
                    <joint name="wrist_3_joint" type="hinge" axis="0 0 1"
                           range="-6.283185307179586 6.283185307179586"/>
                    <inertial pos="0 0 -0.01525" mass="0.202" diaginertia="0.00012 0.00012 0.0002"/>
                    <geom name="wrist_3" type="cylinder" pos="0 0 -0.01525" size="0.045 0.01525"
                          material="ur_grey"/>
                    <!-- flange * tool0 of the URDF compose to the identity: tool0 = this frame,
                         z out of the flange (the tool axis). -->
                    <site name="tool0" pos="0 0 0" size="0.005" rgba="0 0 0 0"/>

                    <!-- Robotiq FT 300 (0.3 kg, r 0.0375, h 0.0375). MuJoCo's force/torque
                         sensors read the wrench that the parent (wrist_3_link) applies to this
                         body's subtree (FT body, rod, foam), weight included, in the site frame,
                         torque about the site: World negates it to the real sensor's sign and
                         zeroes the bias. -->
                    <body name="ft300" pos="0 0 0">
                      <inertial pos="0 0 0.01875" mass="0.3" diaginertia="0.000141 0.000141 0.000211"/>
                      <geom name="ft300" type="cylinder" pos="0 0 0.01875" size="0.0375 0.01875"
                            material="black"/>
                      <!-- FT measurement frame, 0.02 m past the flange. -->
                      <site name="ft_sensor" pos="0 0 0.02" size="0.005" rgba="0 0 0 0"/>

                      <!-- Tool rod from 0.037 m to 0.27 m; 0.15 kg is our estimate. -->
                      <body name="tool_rod" pos="0 0 0.1535">
                        <inertial pos="0 0 0" mass="0.15" diaginertia="0.00068 0.00068 0.0000169"/>
                        <geom name="tool_rod" type="cylinder" size="0.015 0.1165" material="ur_grey"/>
                      </body>

                      <!-- Foam tip: the ONE place that sets the foam's compliance (docs/sources.md
                           §0 gives no source: ~3000 N/m, 40 N ~ 13 mm). A 0.02 kg ball on a slide
                           along the tool axis with stiffness 3000 N/m; armature 0.03 kg makes
                           the axial mass 0.05 kg so that the spring (omega = 245 rad/s) is well
                           resolved at 2 ms (omega h = 0.49; Euler's limit is 2); damping 5 N s/m
                           is light (zeta ~ 0.2). The foam compresses at most 30 mm (~90 N). -->
                      <body name="foam" pos="0 0 0.27">
                        <joint name="foam_joint" type="slide" axis="0 0 1" stiffness="3000"
                               damping="5" armature="0.03" range="-0.03 0.01"/>
                        <inertial pos="0 0 0" mass="0.02" diaginertia="3.2e-6 3.2e-6 3.2e-6"/>
                        <geom name="foam" type="sphere" size="0.02" material="foam"/>
                        <!-- The controlled EE point: 0.29 m past the flange when undeflected. -->
                        <site name="tool_tip" pos="0 0 0.02" size="0.006" rgba="1 1 1 0.5"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    </body>
    </body>
  </worldbody>

  <sensor>
    <force name="ft_force" site="ft_sensor"/>
    <torque name="ft_torque" site="ft_sensor"/>
  </sensor>

  <!-- Hardware velocity limits that World's actuation enforces on commands, in the controller's
       input order (base vx, vy in the base frame, wz, then the six arm joints): Ridgeback
       control.yaml (1.1 m/s, 2.0 rad/s) and the UR10 noetic joint_limits.yaml (docs/sources.md §1, §2). -->
  <custom>
    <numeric name="mm_velocity_limit" data="1.1 1.1 2.0 2.094 2.094 3.1416 3.1416 3.1416 3.1416"/>
  </custom>

  <!-- Joint torque inputs of World's servo (stiff PD + bias compensation, computed in C++). The
       ctrlranges are the hardware efforts, which World enforces on the servo torque itself (and
       then switches MuJoCo's ctrl clamping off): UR10 datasheet (330, 330, 150, 56, 56, 56 N m) and the
       URDF's 1000 N / N m for the base. -->
  <actuator>
    <motor name="base_x_joint" joint="base_x_joint" ctrlrange="-1000 1000"/>
    <motor name="base_y_joint" joint="base_y_joint" ctrlrange="-1000 1000"/>
    <motor name="base_yaw_joint" joint="base_yaw_joint" ctrlrange="-1000 1000"/>
    <motor name="shoulder_pan_joint" joint="shoulder_pan_joint" ctrlrange="-330 330"/>
    <motor name="shoulder_lift_joint" joint="shoulder_lift_joint" ctrlrange="-330 330"/>
    <motor name="elbow_joint" joint="elbow_joint" ctrlrange="-150 150"/>
    <motor name="wrist_1_joint" joint="wrist_1_joint" ctrlrange="-56 56"/>
    <motor name="wrist_2_joint" joint="wrist_2_joint" ctrlrange="-56 56"/>
    <motor name="wrist_3_joint" joint="wrist_3_joint" ctrlrange="-56 56"/>
  </actuator>
</mujoco>

<?xml version="1.0"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- kestrel's pinned subset of the MAVLink "minimal" dialect. Names, types and field order follow the
     official definitions; descriptions are our own short notes (units and frames). -->
<mavlink>
  <version>3</version>
  <dialect>0</dialect>
  <enums>
    <enum name="MAV_AUTOPILOT">
      <description>Flight stack family of the sender.</description>
      <entry value="0" name="MAV_AUTOPILOT_GENERIC"><description>Generic autopilot, full support.</description></entry>
      <entry value="1" name="MAV_AUTOPILOT_RESERVED"><description>Reserved.</description></entry>
      <entry value="2" name="MAV_AUTOPILOT_SLUGS"><description>SLUGS.</description></entry>
      <entry value="3" name="MAV_AUTOPILOT_ARDUPILOTMEGA"><description>ArduPilot.</description></entry>
      <entry value="4" name="MAV_AUTOPILOT_OPENPILOT"><description>OpenPilot.</description></entry>
      <entry value="5" name="MAV_AUTOPILOT_GENERIC_WAYPOINTS_ONLY"><description>Generic, waypoints only.</description></entry>
      <entry value="6" name="MAV_AUTOPILOT_GENERIC_WAYPOINTS_AND_SIMPLE_NAVIGATION_ONLY"><description>Generic, waypoints and simple navigation.</description></entry>
      <entry value="7" name="MAV_AUTOPILOT_GENERIC_MISSION_FULL"><description>Generic, full mission support.</description></entry>
      <entry value="8" name="MAV_AUTOPILOT_INVALID"><description>Not a flight controller (e.g. a companion computer or GCS).</description></entry>
      <entry value="9" name="MAV_AUTOPILOT_PPZ"><description>Paparazzi.</description></entry>
      <entry value="10" name="MAV_AUTOPILOT_UDB"><description>UAV Dev Board.</description></entry>
      <entry value="11" name="MAV_AUTOPILOT_FP"><description>FlexiPilot.</description></entry>
      <entry value="12" name="MAV_AUTOPILOT_PX4"><description>PX4.</description></entry>
      <entry value="13" name="MAV_AUTOPILOT_SMACCMPILOT"><description>SMACCMPilot.</description></entry>
      <entry value="14" name="MAV_AUTOPILOT_AUTOQUAD"><description>AutoQuad.</description></entry>
      <entry value="15" name="MAV_AUTOPILOT_ARMAZILA"><description>Armazila.</description></entry>
      <entry value="16" name="MAV_AUTOPILOT_AEROB"><description>Aerob.</description></entry>
      <entry value="17" name="MAV_AUTOPILOT_ASLUAV"><description>ASLUAV.</description></entry>
      <entry value="18" name="MAV_AUTOPILOT_SMARTAP"><description>SmartAP.</description></entry>
      <entry value="19" name="MAV_AUTOPILOT_AIRRAILS"><description>AirRails.</description></entry>
      <entry value="20" name="MAV_AUTOPILOT_REFLEX"><description>Fusion Reflex.</description></entry>
    </enum>
    <enum name="MAV_TYPE">
      <description>Vehicle or component type of the sender.</description>
      <entry value="0" name="MAV_TYPE_GENERIC"><description>Generic micro air vehicle.</description></entry>
      <entry value="1" name="MAV_TYPE_FIXED_WING"><description>Fixed wing aircraft.</description></entry>
      <entry value="2" name="MAV_TYPE_QUADROTOR"><description>Quadrotor.</description></entry>
      <entry value="3" name="MAV_TYPE_COAXIAL"><description>Coaxial helicopter.</description></entry>
      <entry value="4" name="MAV_TYPE_HELICOPTER"><description>Helicopter with tail rotor.</description></entry>
      <entry value="5" name="MAV_TYPE_ANTENNA_TRACKER"><description>Ground antenna tracker.</description></entry>
      <entry value="6" name="MAV_TYPE_GCS"><description>Ground control station.</description></entry>
      <entry value="7" name="MAV_TYPE_AIRSHIP"><description>Controlled airship.</description></entry>
      <entry value="8" name="MAV_TYPE_FREE_BALLOON"><description>Free balloon.</description></entry>
      <entry value="9" name="MAV_TYPE_ROCKET"><description>Rocket.</description></entry>
      <entry value="10" name="MAV_TYPE_GROUND_ROVER"><description>Ground rover.</description></entry>
      <entry value="11" name="MAV_TYPE_SURFACE_BOAT"><description>Surface vessel.</description></entry>
      <entry value="12" name="MAV_TYPE_SUBMARINE"><description>Submarine.</description></entry>
      <entry value="13" name="MAV_TYPE_HEXAROTOR"><description>Hexarotor.</description></entry>
      <entry value="14" name="MAV_TYPE_OCTOROTOR"><description>Octorotor.</description></entry>
      <entry value="15" name="MAV_TYPE_TRICOPTER"><description>Tricopter.</description></entry>
      <entry value="16" name="MAV_TYPE_FLAPPING_WING"><description>Flapping wing.</description></entry>
      <entry value="17" name="MAV_TYPE_KITE"><description>Kite.</description></entry>
      <entry value="18" name="MAV_TYPE_ONBOARD_CONTROLLER"><description>Onboard companion controller (kestrel).</description></entry>
      <entry value="19" name="MAV_TYPE_VTOL_TAILSITTER_DUOROTOR"><description>Two-rotor tailsitter VTOL.</description></entry>
      <entry value="20" name="MAV_TYPE_VTOL_TAILSITTER_QUADROTOR"><description>Quad-rotor tailsitter VTOL.</description></entry>
      <entry value="21" name="MAV_TYPE_VTOL_TILTROTOR"><description>Tiltrotor VTOL.</description></entry>
      <entry value="22" name="MAV_TYPE_VTOL_FIXEDROTOR"><description>VTOL with separate lift and cruise rotors.</description></entry>
      <entry value="23" name="MAV_TYPE_VTOL_TAILSITTER"><description>Tailsitter VTOL.</description></entry>
      <entry value="24" name="MAV_TYPE_VTOL_TILTWING"><description>Tiltwing VTOL.</description></entry>
      <entry value="25" name="MAV_TYPE_VTOL_RESERVED5"><description>Reserved VTOL type.</description></entry>
      <entry value="26" name="MAV_TYPE_GIMBAL"><description>Gimbal.</description></entry>
      <entry value="27" name="MAV_TYPE_ADSB"><description>ADS-B system.</description></entry>
      <entry value="28" name="MAV_TYPE_PARAFOIL"><description>Steerable parafoil.</description></entry>
      <entry value="29" name="MAV_TYPE_DODECAROTOR"><description>Dodecarotor.</description></entry>
      <entry value="30" name="MAV_TYPE_CAMERA"><description>Camera.</description></entry>
      <entry value="31" name="MAV_TYPE_CHARGING_STATION"><description>Charging station.</description></entry>
      <entry value="32" name="MAV_TYPE_FLARM"><description>FLARM collision avoidance system.</description></entry>
      <entry value="33" name="MAV_TYPE_SERVO"><description>Servo.</description></entry>
      <entry value="34" name="MAV_TYPE_ODID"><description>Open Drone ID.</description></entry>
      <entry value="35" name="MAV_TYPE_DECAROTOR"><description>Decarotor.</description></entry>
      <entry value="36" name="MAV_TYPE_BATTERY"><description>Battery.</description></entry>
      <entry value="37" name="MAV_TYPE_PARACHUTE"><description>Parachute.</description></entry>
      <entry value="38" name="MAV_TYPE_LOG"><description>Log component.</description></entry>
      <entry value="39" name="MAV_TYPE_OSD"><description>On-screen display.</description></entry>
      <entry value="40" name="MAV_TYPE_IMU"><description>IMU.</description></entry>
      <entry value="41" name="MAV_TYPE_GPS"><description>GNSS receiver.</description></entry>
      <entry value="42" name="MAV_TYPE_WINCH"><description>Winch.</description></entry>
    </enum>
    <enum name="MAV_MODE_FLAG" bitmask="true">
      <description>Bits of HEARTBEAT.base_mode.</description>
      <entry value="128" name="MAV_MODE_FLAG_SAFETY_ARMED"><description>Motors armed.</description></entry>
      <entry value="64" name="MAV_MODE_FLAG_MANUAL_INPUT_ENABLED"><description>RC input used.</description></entry>
      <entry value="32" name="MAV_MODE_FLAG_HIL_ENABLED"><description>Hardware in the loop.</description></entry>
      <entry value="16" name="MAV_MODE_FLAG_STABILIZE_ENABLED"><description>Attitude stabilisation active.</description></entry>
      <entry value="8" name="MAV_MODE_FLAG_GUIDED_ENABLED"><description>Guided (external setpoints).</description></entry>
      <entry value="4" name="MAV_MODE_FLAG_AUTO_ENABLED"><description>Autonomous navigation.</description></entry>
      <entry value="2" name="MAV_MODE_FLAG_TEST_ENABLED"><description>Test mode.</description></entry>
      <entry value="1" name="MAV_MODE_FLAG_CUSTOM_MODE_ENABLED"><description>custom_mode carries the autopilot mode (PX4: main/sub mode bytes).</description></entry>
    </enum>
    <enum name="MAV_STATE">
      <description>HEARTBEAT.system_status values.</description>
      <entry value="0" name="MAV_STATE_UNINIT"><description>Uninitialised.</description></entry>
      <entry value="1" name="MAV_STATE_BOOT"><description>Booting.</description></entry>
      <entry value="2" name="MAV_STATE_CALIBRATING"><description>Calibrating, not flight-ready.</description></entry>
      <entry value="3" name="MAV_STATE_STANDBY"><description>Grounded and ready (disarmed).</description></entry>
      <entry value="4" name="MAV_STATE_ACTIVE"><description>Active (armed, flying).</description></entry>
      <entry value="5" name="MAV_STATE_CRITICAL"><description>Non-normal state (failsafe), still controllable.</description></entry>
      <entry value="6" name="MAV_STATE_EMERGENCY"><description>Emergency, vehicle may be lost.</description></entry>
      <entry value="7" name="MAV_STATE_POWEROFF"><description>Shutting down.</description></entry>
      <entry value="8" name="MAV_STATE_FLIGHT_TERMINATION"><description>Flight termination active.</description></entry>
    </enum>
    <enum name="MAV_COMPONENT">
      <description>Component ids used by kestrel and its peers (subset).</description>
      <entry value="0" name="MAV_COMP_ID_ALL"><description>Broadcast to all components.</description></entry>
      <entry value="1" name="MAV_COMP_ID_AUTOPILOT1"><description>The flight controller.</description></entry>
      <entry value="100" name="MAV_COMP_ID_CAMERA"><description>First camera.</description></entry>
      <entry value="190" name="MAV_COMP_ID_MISSIONPLANNER"><description>Ground station.</description></entry>
      <entry value="191" name="MAV_COMP_ID_ONBOARD_COMPUTER"><description>Onboard computer (kestrel).</description></entry>
      <entry value="195" name="MAV_COMP_ID_PATHPLANNER"><description>Path planner (MAVSDK default companion id).</description></entry>
    </enum>
  </enums>
  <messages>
    <message id="0" name="HEARTBEAT">
      <description>Presence and state of a system/component, sent at 1 Hz.</description>
      <field type="uint8_t" name="type" enum="MAV_TYPE">Vehicle or component type.</field>
      <field type="uint8_t" name="autopilot" enum="MAV_AUTOPILOT">Flight stack family.</field>
      <field type="uint8_t" name="base_mode" enum="MAV_MODE_FLAG" display="bitmask">Mode flags (MAV_MODE_FLAG bits).</field>
      <field type="uint32_t" name="custom_mode">Autopilot-specific mode; PX4: main mode in byte 2, sub mode in byte 3.</field>
      <field type="uint8_t" name="system_status" enum="MAV_STATE">System state.</field>
      <field type="uint8_t_mavlink_version" name="mavlink_version">Protocol version of the sender's definitions (3).</field>
    </message>
  </messages>
</mavlink>

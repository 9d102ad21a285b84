<?xml version="1.0"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- kestrel's pinned subset of the MAVLink "common" dialect: the messages the module and its simulator
     exchange with PX4 and ground stations. Names, types, field order and extension fields follow the
     official common.xml; descriptions are our own short notes with units and frames. Enums hold the
     entries kestrel needs (MAV_CMD in particular is a small subset). -->
<mavlink>
  <include>standard.xml</include>
  <version>3</version>
  <dialect>0</dialect>
  <enums>
    <enum name="MAV_MODE">
      <description>Predefined base_mode combinations (SET_MODE.base_mode).</description>
      <entry value="0" name="MAV_MODE_PREFLIGHT"><description>Booting or calibrating, no flag set.</description></entry>
      <entry value="80" name="MAV_MODE_STABILIZE_DISARMED"><description>Assisted RC control, disarmed.</description></entry>
      <entry value="208" name="MAV_MODE_STABILIZE_ARMED"><description>Assisted RC control, armed.</description></entry>
      <entry value="64" name="MAV_MODE_MANUAL_DISARMED"><description>Manual RC control, disarmed.</description></entry>
      <entry value="192" name="MAV_MODE_MANUAL_ARMED"><description>Manual RC control, armed.</description></entry>
      <entry value="88" name="MAV_MODE_GUIDED_DISARMED"><description>Guided, disarmed.</description></entry>
      <entry value="216" name="MAV_MODE_GUIDED_ARMED"><description>Guided, armed.</description></entry>
      <entry value="92" name="MAV_MODE_AUTO_DISARMED"><description>Autonomous, disarmed.</description></entry>
      <entry value="220" name="MAV_MODE_AUTO_ARMED"><description>Autonomous, armed.</description></entry>
      <entry value="66" name="MAV_MODE_TEST_DISARMED"><description>Test, disarmed.</description></entry>
      <entry value="194" name="MAV_MODE_TEST_ARMED"><description>Test, armed.</description></entry>
    </enum>
    <enum name="MAV_SYS_STATUS_SENSOR" bitmask="true">
      <description>Sensor and subsystem bits of SYS_STATUS.</description>
      <entry value="1" name="MAV_SYS_STATUS_SENSOR_3D_GYRO"><description>3D gyro.</description></entry>
      <entry value="2" name="MAV_SYS_STATUS_SENSOR_3D_ACCEL"><description>3D accelerometer.</description></entry>
      <entry value="4" name="MAV_SYS_STATUS_SENSOR_3D_MAG"><description>3D magnetometer.</description></entry>
      <entry value="8" name="MAV_SYS_STATUS_SENSOR_ABSOLUTE_PRESSURE"><description>Barometer.</description></entry>
      <entry value="16" name="MAV_SYS_STATUS_SENSOR_DIFFERENTIAL_PRESSURE"><description>Airspeed sensor.</description></entry>
      <entry value="32" name="MAV_SYS_STATUS_SENSOR_GPS"><description>GNSS.</description></entry>
      <entry value="64" name="MAV_SYS_STATUS_SENSOR_OPTICAL_FLOW"><description>Optical flow.</description></entry>
      <entry value="128" name="MAV_SYS_STATUS_SENSOR_VISION_POSITION"><description>Vision position.</description></entry>
      <entry value="256" name="MAV_SYS_STATUS_SENSOR_LASER_POSITION"><description>Laser position.</description></entry>
      <entry value="512" name="MAV_SYS_STATUS_SENSOR_EXTERNAL_GROUND_TRUTH"><description>External ground truth.</description></entry>
      <entry value="1024" name="MAV_SYS_STATUS_SENSOR_ANGULAR_RATE_CONTROL"><description>Rate control.</description></entry>
      <entry value="2048" name="MAV_SYS_STATUS_SENSOR_ATTITUDE_STABILIZATION"><description>Attitude control.</description></entry>
      <entry value="4096" name="MAV_SYS_STATUS_SENSOR_YAW_POSITION"><description>Yaw position control.</description></entry>
      <entry value="8192" name="MAV_SYS_STATUS_SENSOR_Z_ALTITUDE_CONTROL"><description>Altitude control.</description></entry>
      <entry value="16384" name="MAV_SYS_STATUS_SENSOR_XY_POSITION_CONTROL"><description>Horizontal position control.</description></entry>
      <entry value="32768" name="MAV_SYS_STATUS_SENSOR_MOTOR_OUTPUTS"><description>Motor outputs.</description></entry>
      <entry value="65536" name="MAV_SYS_STATUS_SENSOR_RC_RECEIVER"><description>RC receiver.</description></entry>
      <entry value="131072" name="MAV_SYS_STATUS_SENSOR_3D_GYRO2"><description>Second gyro.</description></entry>
      <entry value="262144" name="MAV_SYS_STATUS_SENSOR_3D_ACCEL2"><description>Second accelerometer.</description></entry>
      <entry value="524288" name="MAV_SYS_STATUS_SENSOR_3D_MAG2"><description>Second magnetometer.</description></entry>
      <entry value="1048576" name="MAV_SYS_STATUS_GEOFENCE"><description>Geofence.</description></entry>
      <entry value="2097152" name="MAV_SYS_STATUS_AHRS"><description>AHRS.</description></entry>
      <entry value="4194304" name="MAV_SYS_STATUS_TERRAIN"><description>Terrain.</description></entry>
      <entry value="8388608" name="MAV_SYS_STATUS_REVERSE_MOTOR"><description>Reversed motors.</description></entry>
      <entry value="16777216" name="MAV_SYS_STATUS_LOGGING"><description>Logging.</description></entry>
      <entry value="33554432" name="MAV_SYS_STATUS_SENSOR_BATTERY"><description>Battery.</description></entry>
      <entry value="67108864" name="MAV_SYS_STATUS_SENSOR_PROXIMITY"><description>Proximity sensor.</description></entry>
      <entry value="134217728" name="MAV_SYS_STATUS_SENSOR_SATCOM"><description>Satellite link.</description></entry>
      <entry value="268435456" name="MAV_SYS_STATUS_PREARM_CHECK"><description>Pre-arm checks.</description></entry>
      <entry value="536870912" name="MAV_SYS_STATUS_OBSTACLE_AVOIDANCE"><description>Obstacle avoidance.</description></entry>
      <entry value="1073741824" name="MAV_SYS_STATUS_SENSOR_PROPULSION"><description>Propulsion.</description></entry>
      <entry value="2147483648" name="MAV_SYS_STATUS_EXTENSION_USED"><description>The *_extended fields are in use.</description></entry>
    </enum>
    <enum name="MAV_SYS_STATUS_SENSOR_EXTENDED" bitmask="true">
      <description>Bits of the SYS_STATUS *_extended fields.</description>
      <entry value="1" name="MAV_SYS_STATUS_RECOVERY_SYSTEM"><description>Recovery system (parachute etc.).</description></entry>
    </enum>
    <enum name="MAV_FRAME">
      <description>Coordinate frames.</description>
      <entry value="0" name="MAV_FRAME_GLOBAL"><description>WGS84 lat/lon in deg, altitude MSL in m.</description></entry>
      <entry value="1" name="MAV_FRAME_LOCAL_NED"><description>Local NED, origin fixed to earth (the estimator origin).</description></entry>
      <entry value="2" name="MAV_FRAME_MISSION"><description>Not a frame: a mission command.</description></entry>
      <entry value="3" name="MAV_FRAME_GLOBAL_RELATIVE_ALT"><description>WGS84, altitude relative to home.</description></entry>
      <entry value="4" name="MAV_FRAME_LOCAL_ENU"><description>Local ENU, origin fixed to earth.</description></entry>
      <entry value="5" name="MAV_FRAME_GLOBAL_INT"><description>WGS84 deg * 1e7, altitude MSL.</description></entry>
      <entry value="6" name="MAV_FRAME_GLOBAL_RELATIVE_ALT_INT"><description>WGS84 deg * 1e7, altitude relative to home.</description></entry>
      <entry value="7" name="MAV_FRAME_LOCAL_OFFSET_NED"><description>NED axes, origin travels with the vehicle.</description></entry>
      <entry value="8" name="MAV_FRAME_BODY_NED"><description>Deprecated: positions as LOCAL_NED, velocities in the body frame.</description></entry>
      <entry value="9" name="MAV_FRAME_BODY_OFFSET_NED"><description>Deprecated: same as BODY_FRD.</description></entry>
      <entry value="10" name="MAV_FRAME_GLOBAL_TERRAIN_ALT"><description>WGS84, altitude above terrain.</description></entry>
      <entry value="11" name="MAV_FRAME_GLOBAL_TERRAIN_ALT_INT"><description>WGS84 deg * 1e7, altitude above terrain.</description></entry>
      <entry value="12" name="MAV_FRAME_BODY_FRD"><description>Body frame forward-right-down, origin on the vehicle.</description></entry>
      <entry value="20" name="MAV_FRAME_LOCAL_FRD"><description>Local FRD, origin and heading fixed to earth.</description></entry>
      <entry value="21" name="MAV_FRAME_LOCAL_FLU"><description>Local FLU, origin and heading fixed to earth.</description></entry>
    </enum>
    <enum name="MAV_PARAM_TYPE">
      <description>Type of a parameter's value (always carried in a float field, bytewise).</description>
      <entry value="1" name="MAV_PARAM_TYPE_UINT8"><description>8-bit unsigned.</description></entry>
      <entry value="2" name="MAV_PARAM_TYPE_INT8"><description>8-bit signed.</description></entry>
      <entry value="3" name="MAV_PARAM_TYPE_UINT16"><description>16-bit unsigned.</description></entry>
      <entry value="4" name="MAV_PARAM_TYPE_INT16"><description>16-bit signed.</description></entry>
      <entry value="5" name="MAV_PARAM_TYPE_UINT32"><description>32-bit unsigned.</description></entry>
      <entry value="6" name="MAV_PARAM_TYPE_INT32"><description>32-bit signed.</description></entry>
      <entry value="7" name="MAV_PARAM_TYPE_UINT64"><description>64-bit unsigned.</description></entry>
      <entry value="8" name="MAV_PARAM_TYPE_INT64"><description>64-bit signed.</description></entry>
      <entry value="9" name="MAV_PARAM_TYPE_REAL32"><description>32-bit float.</description></entry>
      <entry value="10" name="MAV_PARAM_TYPE_REAL64"><description>64-bit float.</description></entry>
    </enum>
    <enum name="MISSION_STATE">
      <description>Mission execution state (MISSION_CURRENT).</description>
      <entry value="0" name="MISSION_STATE_UNKNOWN"><description>Not reported.</description></entry>
      <entry value="1" name="MISSION_STATE_NO_MISSION"><description>No mission on the vehicle.</description></entry>
      <entry value="2" name="MISSION_STATE_NOT_STARTED"><description>Mission loaded, not started.</description></entry>
      <entry value="3" name="MISSION_STATE_ACTIVE"><description>Mission running.</description></entry>
      <entry value="4" name="MISSION_STATE_PAUSED"><description>Mission paused.</description></entry>
      <entry value="5" name="MISSION_STATE_COMPLETE"><description>Last item done.</description></entry>
    </enum>
    <enum name="MAV_MISSION_TYPE">
      <description>Which plan a mission-protocol message refers to.</description>
      <entry value="0" name="MAV_MISSION_TYPE_MISSION"><description>Mission items.</description></entry>
      <entry value="1" name="MAV_MISSION_TYPE_FENCE"><description>Geofence items.</description></entry>
      <entry value="2" name="MAV_MISSION_TYPE_RALLY"><description>Rally points.</description></entry>
      <entry value="255" name="MAV_MISSION_TYPE_ALL"><description>All plans (clear only).</description></entry>
    </enum>
    <enum name="MAV_MISSION_RESULT">
      <description>MISSION_ACK results.</description>
      <entry value="0" name="MAV_MISSION_ACCEPTED"><description>Accepted.</description></entry>
      <entry value="1" name="MAV_MISSION_ERROR"><description>Generic error.</description></entry>
      <entry value="2" name="MAV_MISSION_UNSUPPORTED_FRAME"><description>Frame not supported.</description></entry>
      <entry value="3" name="MAV_MISSION_UNSUPPORTED"><description>Command not supported.</description></entry>
      <entry value="4" name="MAV_MISSION_NO_SPACE"><description>Out of storage.</description></entry>
      <entry value="5" name="MAV_MISSION_INVALID"><description>A parameter is invalid.</description></entry>
      <entry value="6" name="MAV_MISSION_INVALID_PARAM1"><description>param1 invalid.</description></entry>
      <entry value="7" name="MAV_MISSION_INVALID_PARAM2"><description>param2 invalid.</description></entry>
      <entry value="8" name="MAV_MISSION_INVALID_PARAM3"><description>param3 invalid.</description></entry>
      <entry value="9" name="MAV_MISSION_INVALID_PARAM4"><description>param4 invalid.</description></entry>
      <entry value="10" name="MAV_MISSION_INVALID_PARAM5_X"><description>x / param5 invalid.</description></entry>
      <entry value="11" name="MAV_MISSION_INVALID_PARAM6_Y"><description>y / param6 invalid.</description></entry>
      <entry value="12" name="MAV_MISSION_INVALID_PARAM7"><description>z / param7 invalid.</description></entry>
      <entry value="13" name="MAV_MISSION_INVALID_SEQUENCE"><description>Item out of sequence.</description></entry>
      <entry value="14" name="MAV_MISSION_DENIED"><description>Not accepting items.</description></entry>
      <entry value="15" name="MAV_MISSION_OPERATION_CANCELLED"><description>Transaction cancelled.</description></entry>
    </enum>
    <enum name="MAV_CMD">
      <description>Command ids (COMMAND_LONG, mission items); the subset kestrel and its simulator use.</description>
      <entry value="16" name="MAV_CMD_NAV_WAYPOINT"><description>Fly to a waypoint.</description></entry>
      <entry value="17" name="MAV_CMD_NAV_LOITER_UNLIM"><description>Loiter indefinitely.</description></entry>
      <entry value="20" name="MAV_CMD_NAV_RETURN_TO_LAUNCH"><description>Return to launch.</description></entry>
      <entry value="21" name="MAV_CMD_NAV_LAND"><description>Land.</description></entry>
      <entry value="22" name="MAV_CMD_NAV_TAKEOFF"><description>Take off.</description></entry>
      <entry value="176" name="MAV_CMD_DO_SET_MODE"><description>Set mode: param1 base_mode, param2 main mode, param3 sub mode (PX4).</description></entry>
      <entry value="177" name="MAV_CMD_DO_JUMP"><description>Jump to a mission item.</description></entry>
      <entry value="178" name="MAV_CMD_DO_CHANGE_SPEED"><description>Change speed, m/s.</description></entry>
      <entry value="179" name="MAV_CMD_DO_SET_HOME"><description>Set home position.</description></entry>
      <entry value="224" name="MAV_CMD_DO_SET_MISSION_CURRENT"><description>Set the current mission item.</description></entry>
      <entry value="246" name="MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN"><description>Reboot or shut down.</description></entry>
      <entry value="300" name="MAV_CMD_MISSION_START"><description>Start the mission (PX4 also arms).</description></entry>
      <entry value="400" name="MAV_CMD_COMPONENT_ARM_DISARM"><description>param1 1 arms, 0 disarms.</description></entry>
      <entry value="511" name="MAV_CMD_SET_MESSAGE_INTERVAL"><description>param1 msgid, param2 interval in us.</description></entry>
      <entry value="512" name="MAV_CMD_REQUEST_MESSAGE"><description>param1 msgid: send it once.</description></entry>
      <entry value="520" name="MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES"><description>Request AUTOPILOT_VERSION.</description></entry>
    </enum>
    <enum name="MAV_RESULT">
      <description>COMMAND_ACK results.</description>
      <entry value="0" name="MAV_RESULT_ACCEPTED"><description>Accepted and executed or executing.</description></entry>
      <entry value="1" name="MAV_RESULT_TEMPORARILY_REJECTED"><description>Valid but not now (PX4: offboard refused).</description></entry>
      <entry value="2" name="MAV_RESULT_DENIED"><description>Invalid, will not succeed if retried.</description></entry>
      <entry value="3" name="MAV_RESULT_UNSUPPORTED"><description>Unknown command.</description></entry>
      <entry value="4" name="MAV_RESULT_FAILED"><description>Executed but failed.</description></entry>
      <entry value="5" name="MAV_RESULT_IN_PROGRESS"><description>Still executing; progress field valid.</description></entry>
      <entry value="6" name="MAV_RESULT_CANCELLED"><description>Cancelled.</description></entry>
      <entry value="7" name="MAV_RESULT_COMMAND_LONG_ONLY"><description>Only accepted as COMMAND_LONG.</description></entry>
      <entry value="8" name="MAV_RESULT_COMMAND_INT_ONLY"><description>Only accepted as COMMAND_INT.</description></entry>
      <entry value="9" name="MAV_RESULT_COMMAND_UNSUPPORTED_MAV_FRAME"><description>Frame not supported.</description></entry>
      <entry value="10" name="MAV_RESULT_NOT_IN_CONTROL"><description>Sender is not in control.</description></entry>
    </enum>
    <enum name="POSITION_TARGET_TYPEMASK" bitmask="true">
      <description>Ignore bits of SET_POSITION_TARGET_LOCAL_NED.type_mask (a set bit means ignore).</description>
      <entry value="1" name="POSITION_TARGET_TYPEMASK_X_IGNORE"><description>Ignore x.</description></entry>
      <entry value="2" name="POSITION_TARGET_TYPEMASK_Y_IGNORE"><description>Ignore y.</description></entry>
      <entry value="4" name="POSITION_TARGET_TYPEMASK_Z_IGNORE"><description>Ignore z.</description></entry>
      <entry value="8" name="POSITION_TARGET_TYPEMASK_VX_IGNORE"><description>Ignore vx.</description></entry>
      <entry value="16" name="POSITION_TARGET_TYPEMASK_VY_IGNORE"><description>Ignore vy.</description></entry>
      <entry value="32" name="POSITION_TARGET_TYPEMASK_VZ_IGNORE"><description>Ignore vz.</description></entry>
      <entry value="64" name="POSITION_TARGET_TYPEMASK_AX_IGNORE"><description>Ignore afx.</description></entry>
      <entry value="128" name="POSITION_TARGET_TYPEMASK_AY_IGNORE"><description>Ignore afy.</description></entry>
      <entry value="256" name="POSITION_TARGET_TYPEMASK_AZ_IGNORE"><description>Ignore afz.</description></entry>
      <entry value="512" name="POSITION_TARGET_TYPEMASK_FORCE_SET"><description>afx..afz are forces, not accelerations.</description></entry>
      <entry value="1024" name="POSITION_TARGET_TYPEMASK_YAW_IGNORE"><description>Ignore yaw.</description></entry>
      <entry value="2048" name="POSITION_TARGET_TYPEMASK_YAW_RATE_IGNORE"><description>Ignore yaw_rate.</description></entry>
    </enum>
    <enum name="MAV_VTOL_STATE">
      <description>VTOL configuration state.</description>
      <entry value="0" name="MAV_VTOL_STATE_UNDEFINED"><description>Not a VTOL.</description></entry>
      <entry value="1" name="MAV_VTOL_STATE_TRANSITION_TO_FW"><description>Transition to fixed wing.</description></entry>
      <entry value="2" name="MAV_VTOL_STATE_TRANSITION_TO_MC"><description>Transition to multicopter.</description></entry>
      <entry value="3" name="MAV_VTOL_STATE_MC"><description>Multicopter.</description></entry>
      <entry value="4" name="MAV_VTOL_STATE_FW"><description>Fixed wing.</description></entry>
    </enum>
    <enum name="MAV_LANDED_STATE">
      <description>Landed state.</description>
      <entry value="0" name="MAV_LANDED_STATE_UNDEFINED"><description>Unknown.</description></entry>
      <entry value="1" name="MAV_LANDED_STATE_ON_GROUND"><description>On the ground.</description></entry>
      <entry value="2" name="MAV_LANDED_STATE_IN_AIR"><description>In the air.</description></entry>
      <entry value="3" name="MAV_LANDED_STATE_TAKEOFF"><description>Taking off.</description></entry>
      <entry value="4" name="MAV_LANDED_STATE_LANDING"><description>Landing.</description></entry>
    </enum>
    <enum name="MAV_SEVERITY">
      <description>STATUSTEXT severity (syslog order).</description>
      <entry value="0" name="MAV_SEVERITY_EMERGENCY"><description>System unusable.</description></entry>
      <entry value="1" name="MAV_SEVERITY_ALERT"><description>Immediate action needed.</description></entry>
      <entry value="2" name="MAV_SEVERITY_CRITICAL"><description>Critical condition.</description></entry>
      <entry value="3" name="MAV_SEVERITY_ERROR"><description>Error.</description></entry>
      <entry value="4" name="MAV_SEVERITY_WARNING"><description>Warning.</description></entry>
      <entry value="5" name="MAV_SEVERITY_NOTICE"><description>Unusual but not an error.</description></entry>
      <entry value="6" name="MAV_SEVERITY_INFO"><description>Informational.</description></entry>
      <entry value="7" name="MAV_SEVERITY_DEBUG"><description>Debug.</description></entry>
    </enum>
    <enum name="CAMERA_TRACKING_STATUS_FLAGS">
      <description>Camera tracking status.</description>
      <entry value="0" name="CAMERA_TRACKING_STATUS_FLAGS_IDLE"><description>Not tracking.</description></entry>
      <entry value="1" name="CAMERA_TRACKING_STATUS_FLAGS_ACTIVE"><description>Tracking.</description></entry>
      <entry value="2" name="CAMERA_TRACKING_STATUS_FLAGS_ERROR"><description>Tracking error.</description></entry>
    </enum>
    <enum name="CAMERA_TRACKING_MODE">
      <description>Camera tracking mode.</description>
      <entry value="0" name="CAMERA_TRACKING_MODE_NONE"><description>Not tracking.</description></entry>
      <entry value="1" name="CAMERA_TRACKING_MODE_POINT"><description>Tracking a point.</description></entry>
      <entry value="2" name="CAMERA_TRACKING_MODE_RECTANGLE"><description>Tracking a rectangle.</description></entry>
    </enum>
    <enum name="CAMERA_TRACKING_TARGET_DATA" bitmask="true">
      <description>Where the tracked target's data is available.</description>
      <entry value="0" name="CAMERA_TRACKING_TARGET_DATA_NONE"><description>No target data.</description></entry>
      <entry value="1" name="CAMERA_TRACKING_TARGET_DATA_EMBEDDED"><description>Embedded in the image stream.</description></entry>
      <entry value="2" name="CAMERA_TRACKING_TARGET_DATA_RENDERED"><description>Rendered into the image.</description></entry>
      <entry value="4" name="CAMERA_TRACKING_TARGET_DATA_IN_STATUS"><description>In CAMERA_TRACKING_IMAGE_STATUS.</description></entry>
    </enum>
  </enums>
  <messages>
    <message id="1" name="SYS_STATUS">
      <description>System health: sensors present/enabled/healthy, battery, link errors.</description>
      <field type="uint32_t" name="onboard_control_sensors_present" enum="MAV_SYS_STATUS_SENSOR" display="bitmask">Subsystems present (1 = present).</field>
      <field type="uint32_t" name="onboard_control_sensors_enabled" enum="MAV_SYS_STATUS_SENSOR" display="bitmask">Subsystems enabled (1 = enabled).</field>
      <field type="uint32_t" name="onboard_control_sensors_health" enum="MAV_SYS_STATUS_SENSOR" display="bitmask">Subsystems healthy (1 = healthy).</field>
      <field type="uint16_t" name="load" units="d%">Main loop load, 0..1000 per mille.</field>
      <field type="uint16_t" name="voltage_battery" units="mV" invalid="UINT16_MAX">Battery voltage; UINT16_MAX unknown.</field>
      <field type="int16_t" name="current_battery" units="cA" invalid="-1">Battery current in 10 mA; -1 unknown.</field>
      <field type="int8_t" name="battery_remaining" units="%" invalid="-1">Remaining energy 0..100; -1 unknown.</field>
      <field type="uint16_t" name="drop_rate_comm" units="c%">Link drop rate in 0.01 %.</field>
      <field type="uint16_t" name="errors_comm">Link errors (dropped packets).</field>
      <field type="uint16_t" name="errors_count1">Autopilot-specific error counter 1.</field>
      <field type="uint16_t" name="errors_count2">Autopilot-specific error counter 2.</field>
      <field type="uint16_t" name="errors_count3">Autopilot-specific error counter 3.</field>
      <field type="uint16_t" name="errors_count4">Autopilot-specific error counter 4.</field>
      <extensions/>
      <field type="uint32_t" name="onboard_control_sensors_present_extended" enum="MAV_SYS_STATUS_SENSOR_EXTENDED" display="bitmask">Extended subsystems present.</field>
      <field type="uint32_t" name="onboard_control_sensors_enabled_extended" enum="MAV_SYS_STATUS_SENSOR_EXTENDED" display="bitmask">Extended subsystems enabled.</field>
      <field type="uint32_t" name="onboard_control_sensors_health_extended" enum="MAV_SYS_STATUS_SENSOR_EXTENDED" display="bitmask">Extended subsystems healthy.</field>
    </message>
    <message id="2" name="SYSTEM_TIME">
      <description>Sender's wall clock and boot time.</description>
      <field type="uint64_t" name="time_unix_usec" units="us">UNIX time, 0 if unknown.</field>
      <field type="uint32_t" name="time_boot_ms" units="ms">Time since sender boot.</field>
    </message>
    <message id="11" name="SET_MODE">
      <description>Legacy mode change request; PX4 maps it to MAV_CMD_DO_SET_MODE.</description>
      <field type="uint8_t" name="target_system">Target system id.</field>
      <field type="uint8_t" name="base_mode" enum="MAV_MODE">New base_mode.</field>
      <field type="uint32_t" name="custom_mode">New autopilot-specific mode.</field>
    </message>
    <message id="20" name="PARAM_REQUEST_READ">
      <description>Read one parameter by name or index.</description>
      <field type="uint8_t" name="target_system">Target system id.</field>
      <field type="uint8_t" name="target_component">Target component id.</field>
      <field type="char[16]" name="param_id">Parameter name, NUL-padded (no NUL when 16 chars).</field>
      <field type="int16_t" name="param_index" invalid="-1">Index, or -1 to use param_id.</field>
    </message>
    <message id="21" name="PARAM_REQUEST_LIST">
      <description>Request every parameter.</description>
      <field type="uint8_t" name="target_system">Target system id.</field>
      <field type="uint8_t" name="target_component">Target component id.</field>
    </message>
    <message id="22" name="PARAM_VALUE">
      <description>A parameter's value (reply to reads, lists and sets).</description>
      <field type="char[16]" name="param_id">Parameter name, NUL-padded (no NUL when 16 chars).</field>
      <field type="float" name="param_value">Value; non-float types are carried bytewise.</field>
      <field type="uint8_t" name="param_type" enum="MAV_PARAM_TYPE">Type of the value.</field>
      <field type="uint16_t" name="param_count">Number of parameters.</field>
      <field type="uint16_t" name="param_index">Index of this parameter.</field>
    </message>
    <message id="23" name="PARAM_SET">
      <description>Set a parameter; answered with PARAM_VALUE.</description>
      <field type="uint8_t" name="target_system">Target system id.</field>
      <field type="uint8_t" name="target_component">Target component id.</field>
      <field type="char[16]" name="param_id">Parameter name, NUL-padded (no NUL when 16 chars).</field>
      <field type="float" name="param_value">New value.</field>
      <field type="uint8_t" name="param_type" enum="MAV_PARAM_TYPE">Type of the value.</field>
    </message>
    <message id="30" name="ATTITUDE">
      <description>Attitude as Euler angles, body FRD relative to local NED.</description>
      <field type="uint32_t" name="time_boot_ms" units="ms">Time since sender boot.</field>
      <field type="float" name="roll" units="rad">Roll, -pi..pi.</field>
      <field type="float" name="pitch" units="rad">Pitch, -pi..pi.</field>
      <field type="float" name="yaw" units="rad">Yaw (heading from north), -pi..pi.</field>
      <field type="float" name="rollspeed" units="rad/s">Body roll rate.</field>
      <field type="float" name="pitchspeed" units="rad/s">Body pitch rate.</field>
      <field type="float" name="yawspeed" units="rad/s">Body yaw rate.</field>
    </message>
    <message id="32" name="LOCAL_POSITION_NED">
      <description>Fused local position and velocity, local NED frame.</description>
      <field type="uint32_t" name="time_boot_ms" units="ms">Time since sender boot.</field>
      <field type="float" name="x" units="m">North.</field>
      <field type="float" name="y" units="m">East.</field>
      <field type="float" name="z" units="m">Down.</field>
      <field type="float" name="vx" units="m/s">Velocity north.</field>
      <field type="float" name="vy" units="m/s">Velocity east.</field>
      <field type="float" name="vz" units="m/s">Velocity down.</field>
    </message>
    <message id="42" name="MISSION_CURRENT">
      <description>Current mission item and plan state, streamed at about 1 Hz.</description>
      <field type="uint16_t" name="seq">Current item index.</field>
      <extensions/>
      <field type="uint16_t" name="total" invalid="UINT16_MAX">Items on the vehicle; UINT16_MAX no mission.</field>
      <field type="uint8_t" name="mission_state" enum="MISSION_STATE" invalid="0">Mission state.</field>
      <field type="uint8_t" name="mission_mode" invalid="0">0 unknown, 1 in mission mode, 2 suspended.</field>
      <field type="uint32_t" name="mission_id" invalid="0">Id of the on-vehicle mission plan.</field>
      <field type="uint32_t" name="fence_id" invalid="0">Id of the on-vehicle fence plan.</field>
      <field type="uint32_t" name="rally_points_id" invalid="0">Id of the on-vehicle rally plan.</field>
    </message>
    <message id="44" name="MISSION_COUNT">
      <description>Number of items in a plan (download reply, upload start).</description>
      <field type="uint8_t" name="target_system">Target system id.</field>
      <field type="uint8_t" name="target_component">Target component id.</field>
      <field type="uint16_t" name="count">Number of items.</field>
      <extensions/>
      <field type="uint8_t" name="mission_type" enum="MAV_MISSION_TYPE">Plan type.</field>
      <field type="uint32_t" name="opaque_id" invalid="0">Plan id on download; 0 on upload.</field>
    </message>
    <message id="46" name="MISSION_ITEM_REACHED">
      <description>A mission item was reached.</description>
      <field type="uint16_t" name="seq">Index of the item reached.</field>
    </message>
    <message id="47" name="MISSION_ACK">
      <description>End of a mission transaction (type 0 = accepted).</description>
      <field type="uint8_t" name="target_system">Target system id.</field>
      <field type="uint8_t" name="target_component">Target component id.</field>
      <field type="uint8_t" name="type" enum="MAV_MISSION_RESULT">Result.</field>
      <extensions/>
      <field type="uint8_t" name="mission_type" enum="MAV_MISSION_TYPE">Plan type.</field>
      <field type="uint32_t" name="opaque_id" invalid="0">New plan id after an upload.</field>
    </message>
    <message id="51" name="MISSION_REQUEST_INT">
      <description>Request one mission item as MISSION_ITEM_INT.</description>
      <field type="uint8_t" name="target_system">Target system id.</field>
      <field type="uint8_t" name="target_component">Target component id.</field>
      <field type="uint16_t" name="seq">Item index.</field>
      <extensions/>
      <field type="uint8_t" name="mission_type" enum="MAV_MISSION_TYPE">Plan type.</field>
    </message>
    <message id="73" name="MISSION_ITEM_INT">
      <description>One mission item; x/y are deg * 1e7 in global frames, m * 1e4 in local ones.</description>
      <field type="uint8_t" name="target_system">Target system id.</field>
      <field type="uint8_t" name="target_component">Target component id.</field>
      <field type="uint16_t" name="seq">Item index, from 0 without gaps.</field>
      <field type="uint8_t" name="frame" enum="MAV_FRAME">Frame of x, y, z.</field>
      <field type="uint16_t" name="command" enum="MAV_CMD">Command of the item.</field>
      <field type="uint8_t" name="current">1 if this is the current item.</field>
      <field type="uint8_t" name="autocontinue">1 to continue to the next item when done.</field>
      <field type="float" name="param1">Command parameter 1.</field>
      <field type="float" name="param2">Command parameter 2.</field>
      <field type="float" name="param3">Command parameter 3.</field>
      <field type="float" name="param4">Command parameter 4.</field>
      <field type="int32_t" name="x">Parameter 5: latitude deg * 1e7, or local x m * 1e4.</field>
      <field type="int32_t" name="y">Parameter 6: longitude deg * 1e7, or local y m * 1e4.</field>
      <field type="float" name="z">Parameter 7: altitude in m (reference per frame).</field>
      <extensions/>
      <field type="uint8_t" name="mission_type" enum="MAV_MISSION_TYPE">Plan type.</field>
    </message>
    <message id="76" name="COMMAND_LONG">
      <description>A command with seven float parameters; answered with COMMAND_ACK.</description>
      <field type="uint8_t" name="target_system">Target system id.</field>
      <field type="uint8_t" name="target_component">Target component id, 0 for all.</field>
      <field type="uint16_t" name="command" enum="MAV_CMD">Command id.</field>
      <field type="uint8_t" name="confirmation">0 on first send, incremented on each retry.</field>
      <field type="float" name="param1" invalid="NaN">Parameter 1.</field>
      <field type="float" name="param2" invalid="NaN">Parameter 2.</field>
      <field type="float" name="param3" invalid="NaN">Parameter 3.</field>
      <field type="float" name="param4" invalid="NaN">Parameter 4.</field>
      <field type="float" name="param5" invalid="NaN">Parameter 5.</field>
      <field type="float" name="param6" invalid="NaN">Parameter 6.</field>
      <field type="float" name="param7" invalid="NaN">Parameter 7.</field>
    </message>
    <message id="77" name="COMMAND_ACK">
      <description>Result of a command.</description>
      <field type="uint16_t" name="command" enum="MAV_CMD">Command id acknowledged.</field>
      <field type="uint8_t" name="result" enum="MAV_RESULT">Result.</field>
      <extensions/>
      <field type="uint8_t" name="progress" invalid="UINT8_MAX">Progress in % while IN_PROGRESS, or a denial reason.</field>
      <field type="int32_t" name="result_param2">Extra result detail.</field>
      <field type="uint8_t" name="target_system">System id of the command's sender.</field>
      <field type="uint8_t" name="target_component">Component id of the command's sender.</field>
    </message>
    <message id="84" name="SET_POSITION_TARGET_LOCAL_NED">
      <description>Offboard setpoint in a local frame (PX4 accepts frames 1 LOCAL_NED and 8 BODY_NED).</description>
      <field type="uint32_t" name="time_boot_ms" units="ms">Sender time since boot.</field>
      <field type="uint8_t" name="target_system">Target system id.</field>
      <field type="uint8_t" name="target_component">Target component id.</field>
      <field type="uint8_t" name="coordinate_frame" enum="MAV_FRAME">Frame of the setpoint.</field>
      <field type="uint16_t" name="type_mask" enum="POSITION_TARGET_TYPEMASK" display="bitmask">Ignore bits (velocity only: 0x09C7).</field>
      <field type="float" name="x" units="m">Position north (NED).</field>
      <field type="float" name="y" units="m">Position east (NED).</field>
      <field type="float" name="z" units="m">Position down (NED).</field>
      <field type="float" name="vx" units="m/s">Velocity north (NED) or forward (body).</field>
      <field type="float" name="vy" units="m/s">Velocity east (NED) or right (body).</field>
      <field type="float" name="vz" units="m/s">Velocity down.</field>
      <field type="float" name="afx" units="m/s/s">Acceleration (or force if FORCE_SET) north.</field>
      <field type="float" name="afy" units="m/s/s">Acceleration (or force if FORCE_SET) east.</field>
      <field type="float" name="afz" units="m/s/s">Acceleration (or force if FORCE_SET) down.</field>
      <field type="float" name="yaw" units="rad">Absolute heading from north.</field>
      <field type="float" name="yaw_rate" units="rad/s">Yaw rate.</field>
    </message>
    <message id="85" name="POSITION_TARGET_LOCAL_NED">
      <description>The autopilot's current local setpoint (PX4: the controller's, frame always 1).</description>
      <field type="uint32_t" name="time_boot_ms" units="ms">Sender time since boot.</field>
      <field type="uint8_t" name="coordinate_frame" enum="MAV_FRAME">Frame of the setpoint.</field>
      <field type="uint16_t" name="type_mask" enum="POSITION_TARGET_TYPEMASK" display="bitmask">Ignore bits (set for non-finite fields).</field>
      <field type="float" name="x" units="m">Position north (NED).</field>
      <field type="float" name="y" units="m">Position east (NED).</field>
      <field type="float" name="z" units="m">Position down (NED).</field>
      <field type="float" name="vx" units="m/s">Velocity north.</field>
      <field type="float" name="vy" units="m/s">Velocity east.</field>
      <field type="float" name="vz" units="m/s">Velocity down.</field>
      <field type="float" name="afx" units="m/s/s">Acceleration north.</field>
      <field type="float" name="afy" units="m/s/s">Acceleration east.</field>
      <field type="float" name="afz" units="m/s/s">Acceleration down.</field>
      <field type="float" name="yaw" units="rad">Heading from north.</field>
      <field type="float" name="yaw_rate" units="rad/s">Yaw rate.</field>
    </message>
    <message id="111" name="TIMESYNC">
      <description>Time synchronisation request (tc1 = 0) or reply (tc1 = responder time).</description>
      <field type="int64_t" name="tc1" units="ns">Responder timestamp; 0 in a request.</field>
      <field type="int64_t" name="ts1" units="ns">Requester timestamp, echoed in the reply.</field>
      <extensions/>
      <field type="uint8_t" name="target_system">Target system id (reply: the requester).</field>
      <field type="uint8_t" name="target_component">Target component id (reply: the requester).</field>
    </message>
    <message id="245" name="EXTENDED_SYS_STATE">
      <description>VTOL and landed state.</description>
      <field type="uint8_t" name="vtol_state" enum="MAV_VTOL_STATE">VTOL state.</field>
      <field type="uint8_t" name="landed_state" enum="MAV_LANDED_STATE">Landed state.</field>
    </message>
    <message id="253" name="STATUSTEXT">
      <description>Human-readable status line (chunked when longer than 50 chars).</description>
      <field type="uint8_t" name="severity" enum="MAV_SEVERITY">Severity.</field>
      <field type="char[50]" name="text">Text, NUL-padded (no NUL when 50 chars).</field>
      <extensions/>
      <field type="uint16_t" name="id">Id shared by the chunks of one message; 0 if not chunked.</field>
      <field type="uint8_t" name="chunk_seq">Chunk index within id.</field>
    </message>
    <message id="256" name="SETUP_SIGNING">
      <description>Installs a MAVLink 2 signing key (send only over a secure link).</description>
      <field type="uint8_t" name="target_system">Target system id.</field>
      <field type="uint8_t" name="target_component">Target component id.</field>
      <field type="uint8_t[32]" name="secret_key">Signing key.</field>
      <field type="uint64_t" name="initial_timestamp">Signing timestamp to start from, 10 us units since 2015-01-01 UTC.</field>
    </message>
    <message id="275" name="CAMERA_TRACKING_IMAGE_STATUS">
      <description>Camera image tracking state; coordinates are normalised image coordinates 0..1 from top left.</description>
      <field type="uint8_t" name="tracking_status" enum="CAMERA_TRACKING_STATUS_FLAGS">Tracking status.</field>
      <field type="uint8_t" name="tracking_mode" enum="CAMERA_TRACKING_MODE">Tracking mode.</field>
      <field type="uint8_t" name="target_data" enum="CAMERA_TRACKING_TARGET_DATA" display="bitmask">Where target data is available.</field>
      <field type="float" name="point_x" invalid="NaN">Tracked point x, 0..1 (left to right).</field>
      <field type="float" name="point_y" invalid="NaN">Tracked point y, 0..1 (top to bottom).</field>
      <field type="float" name="radius" invalid="NaN">Tracked point radius, 0..1 of image width.</field>
      <field type="float" name="rec_top_x" invalid="NaN">Rectangle top-left x, 0..1.</field>
      <field type="float" name="rec_top_y" invalid="NaN">Rectangle top-left y, 0..1.</field>
      <field type="float" name="rec_bottom_x" invalid="NaN">Rectangle bottom-right x, 0..1.</field>
      <field type="float" name="rec_bottom_y" invalid="NaN">Rectangle bottom-right y, 0..1.</field>
      <extensions/>
      <field type="uint8_t" name="camera_device_id">Camera id (1..6 for non-MAVLink cameras); 0 for the sender itself.</field>
    </message>
  </messages>
</mavlink>

<?xml version="1.0"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- kestrel's pinned subset of the MAVLink "standard" dialect (GLOBAL_POSITION_INT moved here from
     common). Descriptions are our own short notes. -->
<mavlink>
  <include>minimal.xml</include>
  <version>3</version>
  <dialect>0</dialect>
  <messages>
    <message id="33" name="GLOBAL_POSITION_INT">
      <description>Fused global position, WGS84, scaled integers.</description>
      <field type="uint32_t" name="time_boot_ms" units="ms">Time since sender boot.</field>
      <field type="int32_t" name="lat" units="degE7">Latitude, WGS84, deg * 1e7.</field>
      <field type="int32_t" name="lon" units="degE7">Longitude, WGS84, deg * 1e7.</field>
      <field type="int32_t" name="alt" units="mm">Altitude above MSL.</field>
      <field type="int32_t" name="relative_alt" units="mm">Altitude above home.</field>
      <field type="int16_t" name="vx" units="cm/s">Ground speed north (NED x).</field>
      <field type="int16_t" name="vy" units="cm/s">Ground speed east (NED y).</field>
      <field type="int16_t" name="vz" units="cm/s">Ground speed down (NED z).</field>
      <field type="uint16_t" name="hdg" units="cdeg" invalid="UINT16_MAX">Heading 0..35999 cdeg from north; UINT16_MAX if unknown.</field>
    </message>
  </messages>
</mavlink>

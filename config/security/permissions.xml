<?xml version="1.0" encoding="UTF-8"?>
<!--
  DDS-Security permissions of the bench (bench.dds.security: on), signed with the bench CA at set-up
  (the build's security folder holds permissions.p7s). One grant per certificate subject
  (CN = participant name, as bench/dds/security/make_security.sh issues them): each participant may
  publish only its own topics and subscribe only to what it reads; everything else is denied.
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <!-- plant: measurement and the true state; reads feedback (or, with actuator_path: plant, the commands) -->
    <grant name="plant">
      <subject_name>CN=plant,O=HGV bench,C=DE</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2099-12-31T23:59:59</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>measurement</topic><topic>true_state</topic><topic>heartbeat</topic></topics></publish>
        <subscribe><topics><topic>actuator_feedback</topic><topic>surface_command</topic><topic>bench_control</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- controller: the commands and the observer's estimate -->
    <grant name="controller">
      <subject_name>CN=controller,O=HGV bench,C=DE</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2099-12-31T23:59:59</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>surface_command</topic><topic>observer_estimate</topic><topic>heartbeat</topic></topics></publish>
        <subscribe><topics><topic>measurement</topic><topic>bench_control</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- bridge: the servos' feedback and fault acknowledgements -->
    <grant name="bridge">
      <subject_name>CN=bridge,O=HGV bench,C=DE</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2099-12-31T23:59:59</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>actuator_feedback</topic><topic>fault_ack</topic><topic>heartbeat</topic></topics></publish>
        <subscribe><topics><topic>surface_command</topic><topic>fault_command</topic><topic>bench_control</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- launcher: start/stop and the faults; reads the record -->
    <grant name="launcher">
      <subject_name>CN=launcher,O=HGV bench,C=DE</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2099-12-31T23:59:59</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>bench_control</topic><topic>fault_command</topic><topic>heartbeat</topic></topics></publish>
        <subscribe><topics><topic>heartbeat</topic><topic>true_state</topic><topic>observer_estimate</topic><topic>fault_ack</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- latency_ping: the latency benchmark's ping side (on measurement) -->
    <grant name="latency_ping">
      <subject_name>CN=latency_ping,O=HGV bench,C=DE</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2099-12-31T23:59:59</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>measurement</topic><topic>heartbeat</topic></topics></publish>
        <subscribe><topics><topic>surface_command</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- latency_pong: the latency benchmark's pong side (on surface_command) -->
    <grant name="latency_pong">
      <subject_name>CN=latency_pong,O=HGV bench,C=DE</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2099-12-31T23:59:59</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>surface_command</topic><topic>heartbeat</topic></topics></publish>
        <subscribe><topics><topic>measurement</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- intruder: tests only: a valid certificate that may publish nothing -->
    <grant name="intruder">
      <subject_name>CN=intruder,O=HGV bench,C=DE</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2099-12-31T23:59:59</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <subscribe><topics><topic>heartbeat</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>

<?xml version="1.0" encoding="UTF-8"?>
<!--
  The participant profiles of a bench across hosts (bench.hosts with a netns or remote host).
  The launcher writes the run's QoS file, <run>/dds/hgv_qos_hosts.xml: config/qos/hgv_qos.xml
  (bench.dds.qos_profiles) with this file's transport added to its transport descriptors, these
  profiles added to its profiles, @SERVER_ADDRESS@ and @SERVER_PORT@ filled in from bench.hosts
  (the host of discovery_server) and bench.dds.discovery_server_port, and data-sharing off on every
  topic: participants on different hosts share no memory, and namespaces on one machine do share
  /dev/shm, so shared memory (the SHM transport or data-sharing) would carry what is meant to
  cross the network and the figures would not be those of a LAN. Every participant of the run
  reads that file through the plan (bench.dds.qos_profiles, bench.dds.participant_profile).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- UDPv4 on every interface of the participant's host (a netns host has lo and its veth). -->
      <transport_descriptor>
        <transport_id>hgv_udp_hosts</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Discovery through the Fast DDS Discovery Server only (no multicast): the server with
         id 0 (fast-discovery-server -i 0) has the fixed GUID prefix below. -->
    <participant profile_name="hgv_participant_hosts_client">
      <rtps>
        <userTransports><transport_id>hgv_udp_hosts</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>@SERVER_ADDRESS@</address><port>@SERVER_PORT@</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <leaseDuration><sec>60</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- No discovery server placed: multicast discovery (SIMPLE), still UDP only. -->
    <participant profile_name="hgv_participant_hosts_multicast">
      <rtps>
        <userTransports><transport_id>hgv_udp_hosts</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>60</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>

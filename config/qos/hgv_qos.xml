<?xml version="1.0" encoding="UTF-8"?>
<!--
  QoS of the distributed HIL bench: one data_writer and one data_reader profile per topic, named
  after the topic, loaded by name (no QoS value in the code). Why each topic has what it has:
  - measurement, surface_command, actuator_feedback: the loop (lockstep chain, or the 1 kHz
    real-time loop). Only the newest sample matters (writers keep the last 1), but none may be
    lost (reliable: a lost sample would stall lockstep). Their readers keep the last 8: a
    foreign writer's sample, which the reader drops only when it takes it (integrity without
    security, below), must not push the bench's own sample out of a one-deep history before the
    node takes it (a real sample lost costs lockstep a re-send period; and under the load of the
    ASan suite a rogue's surface_command samples, written every 20 ms, were all overwritten
    unseen: none reached the loop, but none was counted either). Every take of these readers
    takes up to its step's answer (older ones are skipped, and counted as stale in the
    real-time loop), so the deeper history changes no value. Delivered by data-sharing (the writer's history in
    shared memory, the reader notified directly): the fastest delivery measured on this machine,
    in the same run as the alternatives (alt_* below; ./bench/hil bench latency, figures in
    bench/tools/latency/README.md). No deadline and no liveliness QoS: each restarts a timer of
    the middleware's event thread on every sample written and read (thread wake-ups on the hop's
    path), and nothing used them: a participant that stops is named by its heartbeat's
    liveliness, a lost step by the chain's own timeouts. Synchronous publication (the default):
    write() delivers in the caller's thread, no publisher thread hand-off.
  - true_state, observer_estimate: the record. Every sample must reach the recorder (reliable,
    keep-all); the writer blocks briefly rather than drop a sample. Data-sharing off (SHM
    transport): with Fast DDS's default (automatic: on for these bounded types) the launcher's
    recorder, which lives across the runs of a session, twice received nothing of the second
    run of ./bench/hil run config/paper-realtime.yaml (participants at their last step, record
    at 0); with it off both runs recorded. Not a latency path: the batches travel every 50 steps.
  - fault_command, fault_ack, bench_control: commands and their answers. Reliable and
    transient-local, so a participant that joins late still gets them. Their readers (and the
    heartbeat's) keep all: with keep-last, samples of a foreign writer, which the reader drops
    only when it takes them (integrity without security, writer_guard.h), pushed the launcher's
    start out of the history before the node took it (a rogue writing bench_control every 20 ms
    stalled the run at step 0); the heartbeat reader's max_instances bounds the names a rogue can
    invent before the bench's own participants announce themselves.
  - heartbeat: keyed by participant; manual-by-topic liveliness asserted by each heartbeat, lease
    3 s: a participant whose loop stops writing falls silent and the launcher names it.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>hgv_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>hgv_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <!-- One machine (the default): shared memory only. Inside user-mode Linux every UDP packet
         costs guest context switches; shared memory halves the wall time per lockstep step. -->
    <participant profile_name="hgv_participant_shm">
      <rtps>
        <userTransports><transport_id>hgv_shm</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>60</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Participants on several machines: the built-in transports (shared memory and UDPv4). -->
    <participant profile_name="hgv_participant">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>60</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- The latency benchmark's UDP alternative: UDPv4 on the loopback interface only, unicast
         discovery to 127.0.0.1 (no multicast, nothing leaves this host). -->
    <participant profile_name="hgv_participant_udp_loopback">
      <rtps>
        <userTransports><transport_id>hgv_udp_loopback</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <discovery_config>
            <leaseDuration><sec>60</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>

    <!-- measurement: plant -> controller -->
    <data_writer profile_name="measurement">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>ON</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="measurement">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>ON</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- surface_command: controller -> bridge (and the plant, in the plant-internal actuator path) -->
    <data_writer profile_name="surface_command">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>ON</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="surface_command">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>ON</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- actuator_feedback: bridge -> plant -->
    <data_writer profile_name="actuator_feedback">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>ON</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="actuator_feedback">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>ON</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- The loop topics with bench.dds.security: on (a secured participant takes <topic>_secured
         where it exists, bench/dds participant.h). Fast DDS refuses data-sharing on protected
         endpoints (the reader would read the writer's history unencrypted), so these are the
         profiles above with data-sharing off: the SHM transport carries the encrypted messages.
         ./bench/hil bench latency measures what that and the encryption cost. -->
    <data_writer profile_name="measurement_secured">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="measurement_secured">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_writer profile_name="surface_command_secured">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="surface_command_secured">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_writer profile_name="actuator_feedback_secured">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="actuator_feedback_secured">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- The latency benchmark's alternatives for the loop topics (./bench/hil bench latency
         measures each in the same run as the bench; the loop topics' profiles above are the
         winner). All reliable, keep-last 1, volatile, as the loop needs. -->
    <!-- the SHM transport carries the data (data-sharing off) -->
    <data_writer profile_name="alt_shm">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="alt_shm">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <!-- data-sharing forced on (the writer's history in shared memory) -->
    <data_writer profile_name="alt_data_sharing">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>ON</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="alt_data_sharing">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>ON</kind></data_sharing>
      </qos>
    </data_reader>
    <!-- Fast DDS's default: data-sharing AUTOMATIC (on for these bounded types) -->
    <data_writer profile_name="alt_auto">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="alt_auto">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>
    <!-- SHM, data-sharing off, no positive ACKNACKs from the readers -->
    <data_writer profile_name="alt_no_positive_acks">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <disablePositiveAcks><enabled>true</enabled></disablePositiveAcks>
      </qos>
    </data_writer>
    <data_reader profile_name="alt_no_positive_acks">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <disablePositiveAcks><enabled>true</enabled></disablePositiveAcks>
      </qos>
    </data_reader>
    <!-- the loop profiles before issue 11: deadline 1 s and liveliness lease 2 s timers -->
    <data_writer profile_name="alt_timers">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>1</sec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period></liveliness>
      </qos>
    </data_writer>
    <data_reader profile_name="alt_timers">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>1</sec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec></lease_duration></liveliness>
      </qos>
    </data_reader>

    <!-- true_state: plant -> recorder -->
    <data_writer profile_name="true_state">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><allocated_samples>256</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>5</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="true_state">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><allocated_samples>256</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- observer_estimate: controller -> recorder -->
    <data_writer profile_name="observer_estimate">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><allocated_samples>256</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>5</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="observer_estimate">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><allocated_samples>256</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- fault_command: launcher -> bridge -->
    <data_writer profile_name="fault_command">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="fault_command">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>1024</max_samples><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- fault_ack: bridge -> launcher -->
    <data_writer profile_name="fault_ack">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="fault_ack">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>1024</max_samples><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- bench_control: launcher -> participants -->
    <data_writer profile_name="bench_control">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="bench_control">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>1024</max_samples><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- heartbeat: every participant -> launcher -->
    <data_writer profile_name="heartbeat">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>3</sec></lease_duration></liveliness>
      </qos>
    </data_writer>
    <data_reader profile_name="heartbeat">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>1024</max_samples><max_instances>64</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>3</sec></lease_duration></liveliness>
      </qos>
    </data_reader>
  </profiles>
</dds>

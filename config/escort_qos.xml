<?xml version="1.0" encoding="UTF-8" ?>
<!-- escort's DDS QoS (Fast DDS 2.9 XML profiles), loaded by every escort process (or the file
     named by ESCORT_QOS_FILE). Profiles: escort_participant (the default), escort_participant_udp
     (ESCORT_TRANSPORT=udp: no shared memory, for separate hosts), and a data_writer / data_reader
     pair per topic, named after the topic. Measurements behind these values: docs/performance.md.
     - lease 1 s, announcement 0.25 s: a killed peer is noticed in about 1 s, not 20 s.
     - every writer: heartbeat 50 ms (Fast DDS: 3 s), so a sample lost on a lossy link is repaired
       within ~50 ms; NACK suppression 10 ms (Fast DDS: 0), since at 0 every reliable send wakes
       the event thread.
     - every history: DYNAMIC_REUSABLE, so a sample does not get a freshly allocated payload.
     - keyed topics: unlimited instances (Fast DDS allows 10; a map has more tiles, a team more robots).
     - escort/pose: MANUAL_BY_TOPIC liveliness plus DEADLINE, death detection free of Fast DDS
       bug #4373; depth 1, transient local, so a world that starts late still gets every hello.
     - escort/report: reliable keep-all, so the convoy's belief misses no cell; volatile said
       explicitly, as a transient-local keep-all writer keeps every sample it ever wrote.
     - escort/clock: no positive ACKs (each ACKNACK woke both ends every tick); a sample counts as
       acknowledged after 2 s: shorter trips a Fast DDS 2.9 assertion on a slow write, longer keeps
       heartbeating a killed peer. escort/team and reports keep positive ACKs.
     - terrain, plan, params, status: transient local, so late joiners get the current state.
     - mission, belief, belief_record: transient local like terrain (keyed tiles; the mission one
       sample): a robot adopts the world's configuration, a restarted convoy its belief record; the
       mission reader keeps 16, so that an outsider's sample cannot replace the world's unseen.
     - rejections: transient local, keep last 1 per robot: the world holds each robot's latest counts. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>escort_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="escort_participant" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>1</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- UDP only (no shared memory): for hosts in separate network namespaces or containers. -->
    <participant profile_name="escort_participant_udp">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>1</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>escort_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- escort/clock: reliable, volatile; keep a few ticks in case a reader lags. -->
    <data_writer profile_name="escort/clock">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <qos><disablePositiveAcks><enabled>true</enabled><duration><sec>2</sec><nanosec>0</nanosec></duration></disablePositiveAcks><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="escort/clock">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <qos><disablePositiveAcks><enabled>true</enabled></disablePositiveAcks><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_reader>

    <!-- escort/team (the convoy relays the team's poses of a tick to the world): like the clock. -->
    <data_writer profile_name="escort/team">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="escort/team">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_reader>

    <data_writer profile_name="escort/terrain">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="escort/terrain">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>

    <data_writer profile_name="escort/mission">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="escort/mission">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>

    <data_writer profile_name="escort/belief">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="escort/belief">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>

    <data_writer profile_name="escort/rejections">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="escort/rejections">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>

    <data_writer profile_name="escort/belief_record">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="escort/belief_record">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>

    <data_writer profile_name="escort/intruders">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
    </data_writer>
    <data_reader profile_name="escort/intruders">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
    </data_reader>

    <data_writer profile_name="escort/pose">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
        <deadline><period><sec>2</sec></period></deadline>
      </qos>
    </data_writer>
    <data_reader profile_name="escort/pose">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
        <deadline><period><sec>2</sec></period></deadline>
      </qos>
    </data_reader>

    <data_writer profile_name="escort/report">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="escort/report">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_reader>

    <data_writer profile_name="escort/plan">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="escort/plan">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>

    <data_writer profile_name="escort/params">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="escort/params">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>

    <data_writer profile_name="escort/status">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_writer>
    <data_reader profile_name="escort/status">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>
  </profiles>
</dds>

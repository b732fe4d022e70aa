<?xml version="1.0" encoding="UTF-8" ?>
<!-- escort's DDS QoS (Fast DDS 2.9 XML profiles). Every escort process loads this file
     (or the one named by ESCORT_QOS_FILE). Topic profiles are named after the topic.
     Why these values:
     - lease 1 s / announcement 0.25 s: a killed peer is noticed in about 1 s, not 20 s.
     - escort/pose: MANUAL_BY_TOPIC liveliness, asserted by the pose every robot writes every 250 ms
       (its latest hello or tick pose), plus DEADLINE: robot death detection that does not suffer
       Fast DDS bug #4373 (AUTOMATIC / MANUAL_BY_PARTICIPANT can hide one dead writer while others of
       the same kind live). Depth 1, transient local: a world that starts late still receives each
       robot's hello. The pose of every lockstep tick travels in the robot's report instead: on this
       topic, each sample restarts two timers (liveliness, deadline) in every reader, and each timer
       restart wakes the reader's event thread.
     - writers: a heartbeat every 50 ms (Fast DDS: 3 s), so that a sample lost on a lossy link is
       repaired within about 50 ms instead of stalling a lockstep tick for seconds. NACK suppression
       10 ms (Fast DDS: 0): every reliable send restarts each reader proxy's suppression timer, and
       in Fast DDS 2.9 restarting an expired timer wakes the event thread, so 0 cost every process
       one event-thread wake-up per tick (~25 us of CPU on this VM); a running timer is not restarted,
       so 10 ms means one wake-up per 10 ms. Lockstep mission: 29 -> 21 context switches per tick,
       CPU -18 %. The price: a NACK for a sample sent less than 10 ms ago is ignored (the reader
       repeats it after the next heartbeat).
     - keyed topics: unlimited instances (Fast DDS allows 10 by default; a map has more tiles and a
       team more robots).
     - reports (a robot's pose, patch and sightings of a tick): reliable keep-all, so the convoy's
       belief never misses a cell and the world's lockstep barrier never misses a pose. Volatile,
       said explicitly: a Fast DDS writer's default is transient local, and a transient-local
       keep-all writer keeps every sample it ever wrote (acknowledged samples are dropped only by
       volatile ones). Every scout held all its reports (its memory grew ~0.7 KB a tick) and
       allocated a new cache change for each; volatile: lockstep CPU a tick -10..-30 % (3 pairs).
     - escort/clock (the lockstep barrier, one sample in flight per tick): positive ACKs disabled
       (readers send only NACKs; a sample counts as acknowledged after 2 s, and depth 16 keeps it
       for repair far longer than a lockstep tick). 2 s because Fast DDS 2.9 asserts (and Debian's
       build aborts) when a write's synchronous delivery takes longer than this duration
       (StatefulWriter::unsent_change_added_to_history, `interval.count() >= 0`): with 200 ms the
       world died so once in CI, writing a clock just after a kill. Not longer: while samples are
       unacknowledged the writer heartbeats every reader, a just-killed one included, and each send
       into a dead peer's shared-memory port can stall ~1 s; with 10 s the world lost the convoy
       after a kill in 2 runs (CI and the stall test), with 2 s in none of 20. 2 s, 1 s and 200 ms
       measured the same (mission and exit).
       Every reader acknowledged every writer
       each 5 ms (its heartbeat response), and each ACKNACK wakes a thread at both ends: nine clock
       readers cost the world 1.3 wake-ups a tick. Lockstep mission: -6 % (3 interleaved pairs);
       on a link losing 10 % of the messages the same mission still matches the one-process run.
       Not on reports: keep-all there must hold a sample until the convoy has it, however long the
       repair takes. Not on escort/team: there it made the convoy's exit wait 1 s for acknowledgments
       that never come, for a gain lost in the noise.
     - terrain, plan, params, status: transient local, so late joiners get the current state.
     - every history: DYNAMIC_REUSABLE memory. Fast DDS's default (PREALLOCATED_WITH_REALLOC) gave the
       keep-all report writer a freshly calloc'ed payload, page faults included, for every sample
       (9 % of a scout's CPU under perf); reusable payloads cut the lockstep mission's CPU by ~7 %. -->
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

<?xml version="1.0" encoding="UTF-8" ?>
<!-- escort-spy --profile config/spy_super_client.xml: the spy as a discovery-server SUPER_CLIENT, which
     the server tells about every participant and endpoint (a plain client learns only of those it
     matches, and the spy's list and qos-check need them all). The server: `fast-discovery-server -i 0
     -l 127.0.0.1 -p 11811` (id 0: the prefix below); the mission's processes: ROS_DISCOVERY_SERVER. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="escort_spy_super_client">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SUPER_CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>127.0.0.1</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <leaseDuration><sec>1</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>

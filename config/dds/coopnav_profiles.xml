<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS 2.9 participant profiles shipped with coopnav. coopnavd.yaml selects the file and
  one profile by name (dds.profiles_file, dds.profile). Fast DDS 2.9 also honours the
  FASTRTPS_DEFAULT_PROFILES_FILE environment variable (the FASTDDS_ name is 3.x only).

  coopnav_default    Fast DDS defaults: UDPv4 on every interface plus shared memory between
                     processes on the same host. Use this to talk to ROS 2 nodes on other hosts.
  coopnav_localhost  UDPv4 on the loopback interface only plus shared memory: nothing leaves the
                     robot's computer (a daemon and its clients on one machine).
  coopnav_shm        Shared memory only: lowest latency, same host only, no network at all.
  coopnav_discovery_client
                     Discovery through a Fast DDS Discovery Server instead of multicast (many
                     robots, networks without multicast): a client of the server with id 0 at
                     127.0.0.1:11811, as started by
                       fast-discovery-server -i 0 -l 127.0.0.1 -p 11811
                     (package fastdds-tools). Change the address to the server's host; the
                     prefix is the server's GUID prefix for -i 0. docs/multi_robot.md.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>coopnav_shm_transport</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>coopnav_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="coopnav_default" is_default_profile="true">
      <rtps>
        <name>coopnav</name>
      </rtps>
    </participant>

    <participant profile_name="coopnav_localhost">
      <rtps>
        <name>coopnav</name>
        <userTransports>
          <transport_id>coopnav_shm_transport</transport_id>
          <transport_id>coopnav_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <participant profile_name="coopnav_shm">
      <rtps>
        <name>coopnav</name>
        <userTransports>
          <transport_id>coopnav_shm_transport</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <participant profile_name="coopnav_discovery_client">
      <rtps>
        <name>coopnav</name>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>

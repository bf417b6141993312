<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS configuration of a flight node talking to sim_node's Fast DDS profile ves_local
  (idl/vesvision_qos.xml): UDPv4 on the loopback interface, unicast discovery through the
  initial peer 127.0.0.1. Fast DDS's shared memory transport is Fast DDS's own: Cyclone talks
  over the UDP locators ves_local also offers (ves_shm, shared memory only, cannot work).
  ParticipantIndex auto with MaxAutoParticipantIndex 31: Fast DDS picks a participant id 0..31
  (its unicast discovery port 7410 + 250 domain + 2 id) and Cyclone must send its discovery to
  every one of them.
  Use: CYCLONEDDS_URI=file://PATH/cyclonedds_ves_local.xml (docs/cosimulation.md).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>

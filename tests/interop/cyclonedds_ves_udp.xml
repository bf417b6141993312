<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS configuration of a flight node talking to sim_node's Fast DDS profile ves_udp
  (idl/vesvision_qos.xml): UDPv4 on the machine's interface (Cyclone's choice), unicast discovery
  through the initial peer. For a sim on another host put its address in Peer (and this host's
  into the sim's ves_udp initialPeersList). ParticipantIndex auto with MaxAutoParticipantIndex 31:
  see cyclonedds_ves_local.xml. Use: CYCLONEDDS_URI=file://PATH/cyclonedds_ves_udp.xml.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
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

<?xml version="1.0"?>
<!-- One exact state for JSBSim's initial-condition object (storesep.models.fdm.canonical_ic):
     format 2 sets the position, orientation, velocity and rates outright, not through setters
     that convert with the state before them. The position is on the equator at the prime
     meridian, at the WGS84 equatorial radius; nothing flies from here: every case sets its own. -->
<initialize name="storesep-canonical" version="2.0">
  <earth_position_angle unit="RAD"> 0.0 </earth_position_angle>
  <position frame="ECEF">
    <x unit="FT"> 20925646.3254593 </x>
    <y unit="FT"> 0.0 </y>
    <z unit="FT"> 0.0 </z>
  </position>
  <orientation unit="RAD" frame="LOCAL">
    <roll> 0.0 </roll>
    <pitch> 0.0 </pitch>
    <yaw> 0.0 </yaw>
  </orientation>
  <velocity unit="FT/SEC" frame="LOCAL">
    <x> 0.0 </x>
    <y> 0.0 </y>
    <z> 0.0 </z>
  </velocity>
  <attitude_rate unit="RAD/SEC" frame="BODY">
    <roll> 0.0 </roll>
    <pitch> 0.0 </pitch>
    <yaw> 0.0 </yaw>
  </attitude_rate>
</initialize>

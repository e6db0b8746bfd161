<?xml version="1.0" encoding="UTF-8"?>
<fcd-export>
 <timestep time="0.00">
  <vehicle id="a" x="24.94010" y="60.17010" angle="90.00" type="bus1" speed="5" pos="1" lane="e_0" slope="0"/>
  <person id="p" x="24.94000" y="60.17000" angle="180.00" speed="1.2" pos="0" edge="e" slope="0"/>
 </timestep>
 <timestep time="0.10">
  <vehicle id="a" x="24.94011" y="60.17010" angle="90.00" type="bus1" speed="5" pos="1.5" lane="e_0" slope="0"/>
 </timestep>
</fcd-export>

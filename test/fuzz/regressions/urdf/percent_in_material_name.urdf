<?xml ve->
<robot name="arl">
  <material name="carbo%n">]/></material>
  <material name="printed">0 1"/></material>
>
 iet>
</robot>

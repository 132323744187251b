<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="crash" instantiationToken="{d6019991-0eb7-831a-63bf-7c0f93038042}" description="The whole crash system (controller, vehicle and occupant FMUs in resources/, wired by their SSD) as one FMU, co-simulated inside by crashsim's algorithm at communication_step, with the study's initial-speed search" author="crash co-simulation FMUs project" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2cs 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="crash" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="J" unit="J"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N.m/rad" unit="N.m/rad"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: calls that went through but deserve attention"/>
    <Category name="logStatusError" description="Errors: refused calls and model failures, with the reason"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance is unusable (for example after a panic)"/>
    <Category name="logCalls" description="Every FMI call with its arguments (verbose; off unless loggingOn)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="154" description="Simulation time (the independent variable)" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="communication_step" valueReference="0" description="Communication step of the inner co-simulation (crashsim's algorithm), whatever step the outer master takes" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="1e-6" max="0.1" start="0.001"/>
    <Boolean name="search_initial_speed" valueReference="1" description="At fmi2ExitInitializationMode, find vehicle.v0 and vehicle.barrier_distance as the study does: the car meets the barrier at impact_speed after precrash_time of control (they then read back the resolved values)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="impact_speed" valueReference="2" description="Speed at first contact with the barrier, for search_initial_speed" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0.1" max="100" start="15.277777777777777"/>
    <Float64 name="precrash_time" valueReference="3" description="Time of control before the impact, for search_initial_speed (a whole number of communication steps)" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0" max="10" start="1.5"/>
    <Float64 name="controller.brake_torque_front" valueReference="4" description="Brake torque demanded at the front axle (&gt;= 0)" causality="output" variability="discrete" initial="calculated" declaredType="N.m"/>
    <Float64 name="controller.brake_torque_rear" valueReference="5" description="Brake torque demanded at the rear axle (&gt;= 0)" causality="output" variability="discrete" initial="calculated" declaredType="N.m"/>
    <Float64 name="controller.suspension_force_front" valueReference="6" description="Active suspension force demanded at the front axle, positive up on the body" causality="output" variability="discrete" initial="calculated" declaredType="N"/>
    <Float64 name="controller.suspension_force_rear" valueReference="7" description="Active suspension force demanded at the rear axle, positive up on the body" causality="output" variability="discrete" initial="calculated" declaredType="N"/>
    <Boolean name="controller.brake_applied_front" valueReference="8" description="ABS relay state of the front axle (true = brake applied)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="controller.brake_applied_rear" valueReference="9" description="ABS relay state of the rear axle (true = brake applied)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="controller.slip_estimate_front" valueReference="10" description="Front slip the controller computed at the latest sample" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="controller.slip_estimate_rear" valueReference="11" description="Rear slip the controller computed at the latest sample" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="vehicle.x" valueReference="12" description="CG longitudinal position since t = 0 (forward positive)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="vehicle.v" valueReference="13" description="CG longitudinal velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="vehicle.a" valueReference="14" description="CG longitudinal acceleration (negative when decelerating)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="vehicle.z" valueReference="15" description="CG heave from static equilibrium (up positive)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="vehicle.z_dot" valueReference="16" description="Heave velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="vehicle.z_ddot" valueReference="17" description="Heave acceleration" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="vehicle.theta" valueReference="18" description="Pitch angle (nose-down positive)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="vehicle.theta_dot" valueReference="19" description="Pitch rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="vehicle.theta_ddot" valueReference="20" description="Pitch acceleration" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="vehicle.omega_front" valueReference="21" description="Front axle spin rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="vehicle.omega_rear" valueReference="22" description="Rear axle spin rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="vehicle.slip_front" valueReference="23" description="Front tyre slip, eq (3a) regularised" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="vehicle.slip_rear" valueReference="24" description="Rear tyre slip, eq (3a) regularised" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="vehicle.tyre_load_front" valueReference="25" description="Front axle tyre load (&gt;= 0; 0 when the wheels are off the road)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="vehicle.tyre_load_rear" valueReference="26" description="Rear axle tyre load (&gt;= 0)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="vehicle.brake_force_front" valueReference="27" description="Front tyre longitudinal force, positive retarding" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="vehicle.brake_force_rear" valueReference="28" description="Rear tyre longitudinal force, positive retarding" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="vehicle.rail_deflection_upper" valueReference="29" description="Upper rail deflection, eq (9a) (0 before contact)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="vehicle.rail_deflection_lower" valueReference="30" description="Lower rail deflection, eq (9b) corrected (0 before contact)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="vehicle.rail_force_upper" valueReference="31" description="Upper rail force, pushing the car back" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="vehicle.rail_force_lower" valueReference="32" description="Lower rail force, pushing the car back" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="vehicle.rail_tip_travel_upper" valueReference="33" description="Travel of the upper rail tip since t = 0; the rail touches when it reaches barrier_distance" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="vehicle.rail_tip_travel_lower" valueReference="34" description="Travel of the lower rail tip since t = 0; the rail touches when it reaches barrier_distance" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="vehicle.crush" valueReference="35" description="CG travel since first contact (0 before)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="vehicle.suspension_travel_front" valueReference="36" description="Front suspension travel from static (body up positive)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="vehicle.suspension_travel_rear" valueReference="37" description="Rear suspension travel from static (body up positive)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Boolean name="vehicle.in_contact" valueReference="38" description="A rail is in contact with the barrier" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="vehicle.wheel_lifted_front" valueReference="39" description="The front wheels are off the road" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="vehicle.wheel_lifted_rear" valueReference="40" description="The rear wheels are off the road" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="vehicle.energy_kinetic" valueReference="41" description="Kinetic energy: body translation and pitch, wheel spin" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="vehicle.energy_potential" valueReference="42" description="Suspension spring and gravity potential energy, relative to static equilibrium" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="vehicle.energy_damper" valueReference="43" description="Energy dissipated in the suspension dampers since t = 0" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="vehicle.energy_brake" valueReference="44" description="Energy dissipated in the brakes since t = 0" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="vehicle.energy_tyre_slip" valueReference="45" description="Energy dissipated by tyre slip since t = 0 (includes energy_tyre_moment)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="vehicle.energy_tyre_moment" valueReference="46" description="Part of energy_tyre_slip: work of the tyre forces' pitch moment (road-level arm z + h, eq 12)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="vehicle.energy_rail" valueReference="47" description="Energy absorbed by the rails since t = 0" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="vehicle.energy_actuator" valueReference="48" description="Work done by the active suspension on the system since t = 0" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="vehicle.energy_initial" valueReference="49" description="Total energy at t = 0" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="vehicle.energy_residual" valueReference="50" description="Balance residual (kinetic + potential + damper + brake + tyre slip + rail - actuator - initial) / initial" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="occupant.x1" valueReference="51" description="Lower-body absolute longitudinal position" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="occupant.x1_dot" valueReference="52" description="Lower-body velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="occupant.x1_ddot" valueReference="53" description="Lower-body acceleration" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="occupant.theta2" valueReference="54" description="Middle-body angle from the vertical (forward positive)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="occupant.theta2_dot" valueReference="55" description="Middle-body angular rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="occupant.theta2_ddot" valueReference="56" description="Middle-body angular acceleration" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="occupant.theta3" valueReference="57" description="Upper-body (head and neck) angle from the vertical (forward positive)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="occupant.theta3_dot" valueReference="58" description="Upper-body angular rate" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="occupant.theta3_ddot" valueReference="59" description="Upper-body angular acceleration" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="occupant.neck_angle" valueReference="60" description="Relative angle theta3 - theta2" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="occupant.neck_angle_ddot" valueReference="61" description="Relative angular acceleration theta3'' - theta2''" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="occupant.lower_body_displacement" valueReference="62" description="Lower-body displacement relative to the vehicle, x1 - x (the lower belt stretch)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="occupant.upper_belt_stretch" valueReference="63" description="Upper belt stretch (eq 22b)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="occupant.head_displacement" valueReference="64" description="Forward travel of the upper-body CG relative to the vehicle CG translation since the start" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="occupant.belt_force_lower" valueReference="65" description="Lower belt spring + damper force, positive when restraining" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="occupant.belt_force_upper" valueReference="66" description="Upper belt spring + damper force, positive when restraining" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="occupant.head_acceleration" valueReference="67" description="Resultant absolute acceleration of the upper-body CG (vehicle heave included, gravity not)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="occupant.chest_acceleration" valueReference="68" description="Resultant absolute acceleration of the middle-body CG (vehicle heave included, gravity not)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="occupant.energy_kinetic" valueReference="69" description="Occupant kinetic energy E (eq 20, corrected)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="occupant.energy_potential" valueReference="70" description="Occupant potential energy V (eq 21, heave included)" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="occupant.energy_dissipated" valueReference="71" description="Energy dissipated in the belt dampers since the start" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="occupant.neck_moment" valueReference="72" description="Neck moment: the pivot-2 spring moment k_r23 (theta3 - theta2), flexion (head forward) positive" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="occupant.neck_axial_force" valueReference="73" description="Axial force of the neck on the head-neck mass at pivot 2, tension positive (gravity included)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="occupant.neck_shear_force" valueReference="74" description="Shear force of the neck on the head-neck mass at pivot 2, perpendicular to its axis, forward positive" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Int32 name="controller.case" valueReference="75" description="Study case of Table 1: 1 free rolling, 2 ABS, 3 ABS + AS, 4 ABS + anti-pitch, 5 ABS + under-pitch (paper, Table 1)" causality="parameter" variability="fixed" initial="exact" min="1" max="5" start="2"/>
    <Float64 name="controller.slip_release" valueReference="76" description="Slip at which the ABS releases the brake (paper text: 0.3)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.3"/>
    <Float64 name="controller.slip_apply" valueReference="77" description="Slip at which the ABS re-applies the brake (paper text: 0.18); must be below slip_release" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.18"/>
    <Float64 name="controller.brake_torque_max_front" valueReference="78" description="Front axle brake torque when applied (project default: enough to lock the wheels, so the ABS cycles)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m" min="0" max="100000" start="3000"/>
    <Float64 name="controller.brake_torque_max_rear" valueReference="79" description="Rear axle brake torque when applied (project default: enough to lock the wheels)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m" min="0" max="100000" start="1500"/>
    <Float64 name="controller.wheel_radius" valueReference="80" description="Wheel rolling radius used for the slip (project default; must match the vehicle)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.05" max="2" start="0.3"/>
    <Float64 name="controller.slip_velocity_floor" valueReference="81" description="Slip denominator floor: slip = (v - omega r)/max(|v|, floor) (project default, keeps the slip finite at standstill)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0.001" max="10" start="0.5"/>
    <Float64 name="controller.suspension_force" valueReference="82" description="Active suspension force per axle (paper text: 2000 N per wheel)" causality="parameter" variability="fixed" initial="exact" declaredType="N" min="0" max="100000" start="2000"/>
    <Float64 name="controller.anti_pitch_band" valueReference="83" description="Anti-pitch (case 4): u_front = -u_rear = suspension_force * clip(theta / anti_pitch_band, -1, 1) (project default 0.25 deg)" causality="parameter" variability="fixed" initial="exact" declaredType="rad" min="1e-6" max="1" start="0.004363323129985824"/>
    <Float64 name="controller.sample_period" valueReference="84" description="Controller sample period; outputs change only at sample instants (project default: the default communication step)" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="1e-7" max="10" start="0.001"/>
    <Float64 name="vehicle.v0" valueReference="85" description="Initial forward speed; the wheels start rolling without slip (scenario parameter)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="-100" max="100" start="15"/>
    <Float64 name="vehicle.barrier_distance" valueReference="86" description="Gap at t = 0 between the rail tips and the barrier; large = barrier far away (scenario parameter)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="1000000" start="1000"/>
    <Float64 name="vehicle.mass" valueReference="87" description="Body mass m (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="1" max="100000" start="1200"/>
    <Float64 name="vehicle.pitch_inertia" valueReference="88" description="Pitch moment of inertia I_yy about the CG (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="1" max="1000000" start="1490"/>
    <Float64 name="vehicle.k_susp_front" valueReference="89" description="Front suspension stiffness k_Sf (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="1" max="100000000" start="36500"/>
    <Float64 name="vehicle.k_susp_rear" valueReference="90" description="Rear suspension stiffness k_Sr (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="1" max="100000000" start="27500"/>
    <Float64 name="vehicle.c_susp_front" valueReference="91" description="Front suspension damping c_f (paper); &gt; 0, it also sets how a lifted wheel drops" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0.001" max="10000000" start="2200"/>
    <Float64 name="vehicle.c_susp_rear" valueReference="92" description="Rear suspension damping c_r (paper); &gt; 0" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0.001" max="10000000" start="1800"/>
    <Float64 name="vehicle.l_front" valueReference="93" description="CG to front axle l_f; the rail tips are as far ahead (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.001" max="10" start="1.185"/>
    <Float64 name="vehicle.l_rear" valueReference="94" description="CG to rear axle l_r (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.001" max="10" start="1.58"/>
    <Float64 name="vehicle.cg_height" valueReference="95" description="CG height above the road h (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="5" start="0.452"/>
    <Float64 name="vehicle.e_upper" valueReference="96" description="Upper rail height above the CG e_1 (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="2" start="0.15"/>
    <Float64 name="vehicle.e_lower" valueReference="97" description="Lower rail depth below the CG e_2 (project default: a load path below the CG pitches the car nose-down)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="2" start="0.25"/>
    <Int32 name="vehicle.upper_rail_stages" valueReference="98" description="Upper rail curve: Number of stages in use; stiffness entries and stage ends beyond it are ignored" causality="parameter" variability="fixed" initial="exact" min="1" max="6" start="4"/>
    <Float64 name="vehicle.upper_rail_stiffness_1" valueReference="99" description="Upper rail curve: Slope of stage 1, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="2100000"/>
    <Float64 name="vehicle.upper_rail_stiffness_2" valueReference="100" description="Upper rail curve: Slope of stage 2, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="35500"/>
    <Float64 name="vehicle.upper_rail_stiffness_3" valueReference="101" description="Upper rail curve: Slope of stage 3, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="120000"/>
    <Float64 name="vehicle.upper_rail_stiffness_4" valueReference="102" description="Upper rail curve: Slope of stage 4, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="900000"/>
    <Float64 name="vehicle.upper_rail_stiffness_5" valueReference="103" description="Upper rail curve: Slope of stage 5, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="0"/>
    <Float64 name="vehicle.upper_rail_stiffness_6" valueReference="104" description="Upper rail curve: Slope of stage 6, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="0"/>
    <Float64 name="vehicle.upper_rail_stage_end_1" valueReference="105" description="Upper rail curve: Deflection where stage 1 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0.04"/>
    <Float64 name="vehicle.upper_rail_stage_end_2" valueReference="106" description="Upper rail curve: Deflection where stage 2 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0.35"/>
    <Float64 name="vehicle.upper_rail_stage_end_3" valueReference="107" description="Upper rail curve: Deflection where stage 3 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0.6"/>
    <Float64 name="vehicle.upper_rail_stage_end_4" valueReference="108" description="Upper rail curve: Deflection where stage 4 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0"/>
    <Float64 name="vehicle.upper_rail_stage_end_5" valueReference="109" description="Upper rail curve: Deflection where stage 5 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0"/>
    <Int32 name="vehicle.lower_rail_stages" valueReference="110" description="Lower rail curve: Number of stages in use; stiffness entries and stage ends beyond it are ignored" causality="parameter" variability="fixed" initial="exact" min="1" max="6" start="4"/>
    <Float64 name="vehicle.lower_rail_stiffness_1" valueReference="111" description="Lower rail curve: Slope of stage 1, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="3400000"/>
    <Float64 name="vehicle.lower_rail_stiffness_2" valueReference="112" description="Lower rail curve: Slope of stage 2, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="61300"/>
    <Float64 name="vehicle.lower_rail_stiffness_3" valueReference="113" description="Lower rail curve: Slope of stage 3, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="200000"/>
    <Float64 name="vehicle.lower_rail_stiffness_4" valueReference="114" description="Lower rail curve: Slope of stage 4, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="1500000"/>
    <Float64 name="vehicle.lower_rail_stiffness_5" valueReference="115" description="Lower rail curve: Slope of stage 5, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="0"/>
    <Float64 name="vehicle.lower_rail_stiffness_6" valueReference="116" description="Lower rail curve: Slope of stage 6, eq (8); stage 1 &gt; 0 (unused beyond the number of stages)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="1000000000" start="0"/>
    <Float64 name="vehicle.lower_rail_stage_end_1" valueReference="117" description="Lower rail curve: Deflection where stage 1 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0.04"/>
    <Float64 name="vehicle.lower_rail_stage_end_2" valueReference="118" description="Lower rail curve: Deflection where stage 2 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0.35"/>
    <Float64 name="vehicle.lower_rail_stage_end_3" valueReference="119" description="Lower rail curve: Deflection where stage 3 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0.6"/>
    <Float64 name="vehicle.lower_rail_stage_end_4" valueReference="120" description="Lower rail curve: Deflection where stage 4 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0"/>
    <Float64 name="vehicle.lower_rail_stage_end_5" valueReference="121" description="Lower rail curve: Deflection where stage 5 ends and the next starts, eq (8); strictly increasing (unused beyond the number of stages - 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="10" start="0"/>
    <Float64 name="vehicle.rail_restitution" valueReference="122" description="Deflection over which an unloading rail's force falls to 0 before it is deactivated for good (project default; paper: small restitution, plastic)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="1e-6" max="1" start="0.01"/>
    <Float64 name="vehicle.front_tyre_barrier_travel" valueReference="123" description="CG travel after first contact at which the front wheels reach the barrier; while the travel is at least this the front tyres carry no longitudinal force (project default; paper text)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="1000" start="0.5"/>
    <Float64 name="vehicle.wheel_radius" valueReference="124" description="Wheel rolling radius r_w (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.05" max="2" start="0.3"/>
    <Float64 name="vehicle.wheel_inertia_front" valueReference="125" description="Front axle spin inertia (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.001" max="1000" start="2"/>
    <Float64 name="vehicle.wheel_inertia_rear" valueReference="126" description="Rear axle spin inertia (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.001" max="1000" start="2"/>
    <Float64 name="vehicle.mu_peak" valueReference="127" description="Peak friction coefficient mu_0 of eq (3b) (project default; 0 switches the tyre forces off)" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="0.9"/>
    <Float64 name="vehicle.slip_peak" valueReference="128" description="Slip lambda_0 at which mu peaks, eq (3b) (project default, inside the ABS window)" causality="parameter" variability="fixed" initial="exact" min="0.001" max="1" start="0.2"/>
    <Float64 name="vehicle.slip_velocity_floor" valueReference="129" description="Slip denominator floor: slip = (v - omega r)/max(|v|, floor) (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0.001" max="10" start="0.5"/>
    <Float64 name="vehicle.actuator_stroke" valueReference="130" description="Active suspension stroke from static in the direction of the force (paper text: 100 mm)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.001" max="1" start="0.1"/>
    <Float64 name="vehicle.actuator_fade" valueReference="131" description="Travel over which the active force fades to 0 before the stroke end (project default); &lt;= actuator_stroke" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="1e-6" max="1" start="0.005"/>
    <Float64 name="vehicle.gravity" valueReference="132" description="Gravitational acceleration (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0" max="100" start="9.81"/>
    <Float64 name="vehicle.internal_step" valueReference="133" description="Internal central-difference step; each fmi2DoStep is sub-stepped, the last sub-step shortened (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="1e-8" max="0.0001" start="1e-5"/>
    <Float64 name="occupant.m1" valueReference="134" description="Lower-body mass, legs and pelvis (paper, secondary impact data)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.001" max="500" start="26.68"/>
    <Float64 name="occupant.m2" valueReference="135" description="Middle-body mass, abdomen, thorax, arms (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.001" max="500" start="46.06"/>
    <Float64 name="occupant.m3" valueReference="136" description="Upper-body mass, neck and head (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.001" max="100" start="5.52"/>
    <Float64 name="occupant.k_r12" valueReference="137" description="Rotational stiffness of pivot 1, acts on theta2 - theta (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m/rad" min="0" max="1000000" start="280"/>
    <Float64 name="occupant.k_r23" valueReference="138" description="Rotational stiffness of pivot 2, acts on theta3 - theta2 (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m/rad" min="0" max="1000000" start="200"/>
    <Float64 name="occupant.l1" valueReference="139" description="Vehicle CG to lower-body CG (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="3" start="0.3"/>
    <Float64 name="occupant.l2" valueReference="140" description="Middle-body length, CG at mid-length (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.001" max="2" start="0.427"/>
    <Float64 name="occupant.l3" valueReference="141" description="Upper-body length, CG at mid-length (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.001" max="2" start="0.24"/>
    <Float64 name="occupant.l4" valueReference="142" description="Lever arm of the upper belt on the middle body, eq 22b (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="2" start="0.3"/>
    <Float64 name="occupant.l5" valueReference="143" description="Vehicle CG to the upper belt anchor (paper)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="3" start="0.35"/>
    <Float64 name="occupant.beta" valueReference="144" description="Angle from the vertical to the line vehicle CG - lower-body CG (project default 60 deg: lower body 0.26 m behind, 0.15 m above the CG)" causality="parameter" variability="fixed" initial="exact" declaredType="rad" min="-3.141592653589793" max="3.141592653589793" start="1.0471975511965976"/>
    <Float64 name="occupant.gamma" valueReference="145" description="Angle from the vertical to the line vehicle CG - upper belt anchor (project default 30 deg: anchor 0.30 m above, 0.175 m behind the CG)" causality="parameter" variability="fixed" initial="exact" declaredType="rad" min="-3.141592653589793" max="3.141592653589793" start="0.5235987755982988"/>
    <Float64 name="occupant.belt_stiffness_total" valueReference="146" description="Total seat-belt stiffness, lower + upper (paper: 98.1 kN/m)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" max="100000000" start="98100"/>
    <Float64 name="occupant.belt_upper_share" valueReference="147" description="Share of stiffness and damping in the upper belt (paper: upper:lower = 2:3)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.4"/>
    <Float64 name="occupant.belt_damping_ratio" valueReference="148" description="Belt damping ratio: c_total = 2 ratio sqrt(k_total (m1+m2+m3)) (paper: 20 %, read as a damping ratio)" causality="parameter" variability="fixed" initial="exact" min="0" max="10" start="0.2"/>
    <Float64 name="occupant.slack_lower" valueReference="149" description="Lower belt slack (paper: zero)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="0.5" start="0"/>
    <Float64 name="occupant.slack_upper" valueReference="150" description="Upper belt slack (paper: zero)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="0.5" start="0"/>
    <Float64 name="occupant.cg_height" valueReference="151" description="Vehicle CG height above the road; only the level of V (paper: 0.452 m)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" max="5" start="0.452"/>
    <Float64 name="occupant.gravity" valueReference="152" description="Gravitational acceleration (project default)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0" max="100" start="9.81"/>
    <Float64 name="occupant.internal_step" valueReference="153" description="Internal central-difference step; must also satisfy internal_step * omega_max &lt;= 1 (project default 1e-4 s: the study's peaks move by &lt; 0.001 % from 1e-5 s)" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="1e-9" max="0.01" start="0.0001"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4"/>
    <Output valueReference="5"/>
    <Output valueReference="6"/>
    <Output valueReference="7"/>
    <Output valueReference="8"/>
    <Output valueReference="9"/>
    <Output valueReference="10"/>
    <Output valueReference="11"/>
    <Output valueReference="12"/>
    <Output valueReference="13"/>
    <Output valueReference="14"/>
    <Output valueReference="15"/>
    <Output valueReference="16"/>
    <Output valueReference="17"/>
    <Output valueReference="18"/>
    <Output valueReference="19"/>
    <Output valueReference="20"/>
    <Output valueReference="21"/>
    <Output valueReference="22"/>
    <Output valueReference="23"/>
    <Output valueReference="24"/>
    <Output valueReference="25"/>
    <Output valueReference="26"/>
    <Output valueReference="27"/>
    <Output valueReference="28"/>
    <Output valueReference="29"/>
    <Output valueReference="30"/>
    <Output valueReference="31"/>
    <Output valueReference="32"/>
    <Output valueReference="33"/>
    <Output valueReference="34"/>
    <Output valueReference="35"/>
    <Output valueReference="36"/>
    <Output valueReference="37"/>
    <Output valueReference="38"/>
    <Output valueReference="39"/>
    <Output valueReference="40"/>
    <Output valueReference="41"/>
    <Output valueReference="42"/>
    <Output valueReference="43"/>
    <Output valueReference="44"/>
    <Output valueReference="45"/>
    <Output valueReference="46"/>
    <Output valueReference="47"/>
    <Output valueReference="48"/>
    <Output valueReference="49"/>
    <Output valueReference="50"/>
    <Output valueReference="51"/>
    <Output valueReference="52"/>
    <Output valueReference="53"/>
    <Output valueReference="54"/>
    <Output valueReference="55"/>
    <Output valueReference="56"/>
    <Output valueReference="57"/>
    <Output valueReference="58"/>
    <Output valueReference="59"/>
    <Output valueReference="60"/>
    <Output valueReference="61"/>
    <Output valueReference="62"/>
    <Output valueReference="63"/>
    <Output valueReference="64"/>
    <Output valueReference="65"/>
    <Output valueReference="66"/>
    <Output valueReference="67"/>
    <Output valueReference="68"/>
    <Output valueReference="69"/>
    <Output valueReference="70"/>
    <Output valueReference="71"/>
    <Output valueReference="72"/>
    <Output valueReference="73"/>
    <Output valueReference="74"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
  </ModelStructure>
</fmiModelDescription>

# 50 robots fetching 50 totes across the MovingAI warehouse-10-20-10-2-1 map (161 x 63 cells):
# `lockstep generate --robots 50 --objects 50 --seed 1`, with bodies sized for the 1 m cells.
name: warehouse-50
map: ../../data/movingai/warehouse-10-20-10-2-1.map
robots:
  - {name: r1, start: p6292, spec: "F in(o1, p264)"}
  - {name: r2, start: p1614, spec: "F in(o2, p4977)"}
  - {name: r3, start: p3881, spec: "F in(o3, p5112)"}
  - {name: r4, start: p1624, spec: "F in(o4, p8445)"}
  - {name: r5, start: p4177, spec: "F in(o5, p2213)"}
  - {name: r6, start: p4333, spec: "F in(o6, p9020)"}
  - {name: r7, start: p8402, spec: "F in(o7, p5080)"}
  - {name: r8, start: p3132, spec: "F in(o8, p7749)"}
  - {name: r9, start: p4510, spec: "F in(o9, p5088)"}
  - {name: r10, start: p5619, spec: "F in(o10, p3657)"}
  - {name: r11, start: p640, spec: "F in(o11, p5602)"}
  - {name: r12, start: p8909, spec: "F in(o12, p9907)"}
  - {name: r13, start: p1437, spec: "F in(o13, p6943)"}
  - {name: r14, start: p8847, spec: "F in(o14, p7489)"}
  - {name: r15, start: p4538, spec: "F in(o15, p1642)"}
  - {name: r16, start: p8978, spec: "F in(o16, p8396)"}
  - {name: r17, start: p7417, spec: "F in(o17, p2762)"}
  - {name: r18, start: p8592, spec: "F in(o18, p2122)"}
  - {name: r19, start: p9490, spec: "F in(o19, p4518)"}
  - {name: r20, start: p6067, spec: "F in(o20, p1437)"}
  - {name: r21, start: p949, spec: "F in(o21, p2575)"}
  - {name: r22, start: p6261, spec: "F in(o22, p3637)"}
  - {name: r23, start: p8678, spec: "F in(o23, p694)"}
  - {name: r24, start: p5521, spec: "F in(o24, p2430)"}
  - {name: r25, start: p1445, spec: "F in(o25, p8953)"}
  - {name: r26, start: p8924, spec: "F in(o26, p9683)"}
  - {name: r27, start: p1679, spec: "F in(o27, p461)"}
  - {name: r28, start: p270, spec: "F in(o28, p6509)"}
  - {name: r29, start: p2174, spec: "F in(o29, p9808)"}
  - {name: r30, start: p1219, spec: "F in(o30, p5305)"}
  - {name: r31, start: p3232, spec: "F in(o31, p3624)"}
  - {name: r32, start: p2083, spec: "F in(o32, p6286)"}
  - {name: r33, start: p1313, spec: "F in(o33, p4621)"}
  - {name: r34, start: p9399, spec: "F in(o34, p1774)"}
  - {name: r35, start: p492, spec: "F in(o35, p3371)"}
  - {name: r36, start: p4063, spec: "F in(o36, p6596)"}
  - {name: r37, start: p6560, spec: "F in(o37, p7231)"}
  - {name: r38, start: p3238, spec: "F in(o38, p9920)"}
  - {name: r39, start: p6973, spec: "F in(o39, p8554)"}
  - {name: r40, start: p7051, spec: "F in(o40, p2862)"}
  - {name: r41, start: p6542, spec: "F in(o41, p6990)"}
  - {name: r42, start: p1924, spec: "F in(o42, p3365)"}
  - {name: r43, start: p7070, spec: "F in(o43, p8503)"}
  - {name: r44, start: p9837, spec: "F in(o44, p5488)"}
  - {name: r45, start: p4999, spec: "F in(o45, p9214)"}
  - {name: r46, start: p8047, spec: "F in(o46, p3179)"}
  - {name: r47, start: p3847, spec: "F in(o47, p342)"}
  - {name: r48, start: p9197, spec: "F in(o48, p8035)"}
  - {name: r49, start: p3666, spec: "F in(o49, p2600)"}
  - {name: r50, start: p6003, spec: "F in(o50, p4103)"}
objects:
  - {name: o1, start: p2600}
  - {name: o2, start: p3528}
  - {name: o3, start: p6004}
  - {name: o4, start: p2139}
  - {name: o5, start: p3095}
  - {name: o6, start: p8844}
  - {name: o7, start: p7593}
  - {name: o8, start: p1669}
  - {name: o9, start: p5006}
  - {name: o10, start: p9505}
  - {name: o11, start: p6482}
  - {name: o12, start: p7176}
  - {name: o13, start: p5462}
  - {name: o14, start: p5940}
  - {name: o15, start: p4575}
  - {name: o16, start: p3391}
  - {name: o17, start: p247}
  - {name: o18, start: p9664}
  - {name: o19, start: p479}
  - {name: o20, start: p1282}
  - {name: o21, start: p7382}
  - {name: o22, start: p3142}
  - {name: o23, start: p8863}
  - {name: o24, start: p2746}
  - {name: o25, start: p9485}
  - {name: o26, start: p4150}
  - {name: o27, start: p7542}
  - {name: o28, start: p209}
  - {name: o29, start: p9685}
  - {name: o30, start: p1958}
  - {name: o31, start: p1915}
  - {name: o32, start: p7500}
  - {name: o33, start: p3521}
  - {name: o34, start: p3871}
  - {name: o35, start: p4641}
  - {name: o36, start: p816}
  - {name: o37, start: p6574}
  - {name: o38, start: p4677}
  - {name: o39, start: p4368}
  - {name: o40, start: p7261}
  - {name: o41, start: p9497}
  - {name: o42, start: p8973}
  - {name: o43, start: p6516}
  - {name: o44, start: p9336}
  - {name: o45, start: p8455}
  - {name: o46, start: p6287}
  - {name: o47, start: p8625}
  - {name: o48, start: p5943}
  - {name: o49, start: p4990}
  - {name: o50, start: p5582}
physics:
  robot_radius: 0.21
  object_radius: 0.18
# lockstep check: what the run must give (docs/scenario-format.md, expect:).
expect:
  planner: decentralized
  satisfied: true
  cost: 4469

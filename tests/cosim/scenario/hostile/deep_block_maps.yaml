# Block maps nested 34 deep under plant: (the root map is level 1, the map holding k31 level 33).
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 46:65: plant.k0.k1.k2.k3.k4.k5.k6.k7.k8.k9.k10.k11.k12.k13.k14.k15.k16.k17.k18.k19.k20.k21.k22.k23.k24.k25.k26.k27.k28.k29.k30: lists and maps nested deeper than 32 levels
name: hostile
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
plant:
  k0:
    k1:
      k2:
        k3:
          k4:
            k5:
              k6:
                k7:
                  k8:
                    k9:
                      k10:
                        k11:
                          k12:
                            k13:
                              k14:
                                k15:
                                  k16:
                                    k17:
                                      k18:
                                        k19:
                                          k20:
                                            k21:
                                              k22:
                                                k23:
                                                  k24:
                                                    k25:
                                                      k26:
                                                        k27:
                                                          k28:
                                                            k29:
                                                              k30:
                                                                k31:
                                                                  k32: 1

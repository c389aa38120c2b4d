-- Regression case: guidance sampled every GUIDDT = 0.04 s (function switch 1, FS1 = 1)
-- instead of every integration pass (FS1 = 0: the nominal case). Own baseline, and the same
-- outcome as the nominal within the study tolerances (sampling the guidance at the step
-- rate must not change the entry).
return require("lib.entry").case("guiddt", {{name = "guiddt", params = {FS1 = 1, GUIDDT = 0.04}}},
                                 {study = true})

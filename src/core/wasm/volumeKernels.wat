;; Volume-gradient scatter for VolumeKeeper, WebAssembly SIMD (128-bit, f64x2): the gradient of the
;; enclosed volume with respect to the control points of one lattice cell, summed over the vertices
;; of that cell,  acc[a,b,c] += (wx_a·wy_b)·wz_c · ∂V/∂x_v.
;;
;; Only MVP + fixed-width SIMD instructions (no relaxed-simd, no FMA): runs on Node 20 and current
;; browsers without flags, and every lane rounds as the plain-JS twin (volumeScatterReference.ts)
;; does, so the two agree bit for bit. Built by scripts/build-wasm.mjs into volumeKernelsBinary.ts;
;; the JS wrapper is VolumeKernels.ts. Layouts (f64, byte pointers):
;;
;;   w     per vertex mx + my + mz weights: wx_0..wx_{mx-1} wy_0.. wz_0..   (stride (mx+my+mz)·8)
;;   g     per vertex ∂V/∂x as [x y][z 0]                                   (stride 32)
;;   acc   per node (a, b, c), c fastest, [x y][z 0]                        (stride 32)
;;
;; Vertices go in pairs: acc += wc₁·g₁ + wc₂·g₂ (wc = (wx_a·wy_b)·wz_c), the odd last one alone.
;; n, mx, my, mz > 0. All loops are do-while loops counting down.
(module
  (import "env" "memory" (memory 1))

  ;; Two vertices an iteration (half the accumulator loads and stores): acc += wc₁·g₁ + wc₂·g₂, then
  ;; the odd last vertex alone (acc += wc·g).
  (func (export "scatterRun")
    (param $n i32) (param $w i32) (param $g i32) (param $mx i32) (param $my i32) (param $mz i32) (param $acc i32)
    (local $stride i32) (local $wy0 i32) (local $wz0 i32) (local $pairs i32)
    (local $pa i32) (local $pb i32) (local $pc i32) (local $q i32)
    (local $a i32) (local $b i32) (local $c i32)
    (local $wa1 f64) (local $wa2 f64) (local $wab1 v128) (local $wab2 v128) (local $wc1 v128) (local $wc2 v128)
    (local $g1xy v128) (local $g1z v128) (local $g2xy v128) (local $g2z v128)

    (local.set $stride (i32.shl (i32.add (i32.add (local.get $mx) (local.get $my)) (local.get $mz)) (i32.const 3)))
    (local.set $wy0 (i32.shl (local.get $mx) (i32.const 3)))
    (local.set $wz0 (i32.shl (i32.add (local.get $mx) (local.get $my)) (i32.const 3)))
    (local.set $pairs (i32.shr_u (local.get $n) (i32.const 1)))
    (if (local.get $pairs) (then
      (loop $vertices
        (local.set $g1xy (v128.load (local.get $g)))
        (local.set $g1z (v128.load offset=16 (local.get $g)))
        (local.set $g2xy (v128.load offset=32 (local.get $g)))
        (local.set $g2z (v128.load offset=48 (local.get $g)))
        (local.set $q (local.get $acc))
        (local.set $pa (local.get $w))
        (local.set $a (local.get $mx))
        (loop $xs
          (local.set $wa1 (f64.load (local.get $pa)))
          (local.set $wa2 (f64.load (i32.add (local.get $pa) (local.get $stride))))
          (local.set $pb (i32.add (local.get $w) (local.get $wy0)))
          (local.set $b (local.get $my))
          (loop $ys
            (local.set $wab1 (f64x2.splat (f64.mul (local.get $wa1) (f64.load (local.get $pb)))))
            (local.set $wab2 (f64x2.splat (f64.mul (local.get $wa2) (f64.load (i32.add (local.get $pb) (local.get $stride))))))
            (local.set $pc (i32.add (local.get $w) (local.get $wz0)))
            (local.set $c (local.get $mz))
            (loop $zs
              (local.set $wc1 (f64x2.mul (local.get $wab1) (f64x2.splat (f64.load (local.get $pc)))))
              (local.set $wc2 (f64x2.mul (local.get $wab2) (f64x2.splat (f64.load (i32.add (local.get $pc) (local.get $stride))))))
              (v128.store (local.get $q) (f64x2.add (v128.load (local.get $q))
                (f64x2.add (f64x2.mul (local.get $wc1) (local.get $g1xy)) (f64x2.mul (local.get $wc2) (local.get $g2xy)))))
              (v128.store offset=16 (local.get $q) (f64x2.add (v128.load offset=16 (local.get $q))
                (f64x2.add (f64x2.mul (local.get $wc1) (local.get $g1z)) (f64x2.mul (local.get $wc2) (local.get $g2z)))))
              (local.set $q (i32.add (local.get $q) (i32.const 32)))
              (local.set $pc (i32.add (local.get $pc) (i32.const 8)))
              (br_if $zs (local.tee $c (i32.sub (local.get $c) (i32.const 1)))))
            (local.set $pb (i32.add (local.get $pb) (i32.const 8)))
            (br_if $ys (local.tee $b (i32.sub (local.get $b) (i32.const 1)))))
          (local.set $pa (i32.add (local.get $pa) (i32.const 8)))
          (br_if $xs (local.tee $a (i32.sub (local.get $a) (i32.const 1)))))
        (local.set $w (i32.add (local.get $w) (i32.shl (local.get $stride) (i32.const 1))))
        (local.set $g (i32.add (local.get $g) (i32.const 64)))
        (br_if $vertices (local.tee $pairs (i32.sub (local.get $pairs) (i32.const 1)))))))
    (if (i32.and (local.get $n) (i32.const 1)) (then
      (call $single (i32.const 1) (local.get $w) (local.get $g) (local.get $mx) (local.get $my) (local.get $mz) (local.get $acc)))))

  (func $single
    (param $n i32) (param $w i32) (param $g i32) (param $mx i32) (param $my i32) (param $mz i32) (param $acc i32)
    (local $stride i32) (local $wy0 i32) (local $wz0 i32)
    (local $pa i32) (local $pb i32) (local $pc i32) (local $q i32)
    (local $a i32) (local $b i32) (local $c i32)
    (local $wa f64) (local $wab v128) (local $wc v128) (local $gxy v128) (local $gz v128)

    (local.set $stride (i32.shl (i32.add (i32.add (local.get $mx) (local.get $my)) (local.get $mz)) (i32.const 3)))
    (local.set $wy0 (i32.shl (local.get $mx) (i32.const 3)))
    (local.set $wz0 (i32.shl (i32.add (local.get $mx) (local.get $my)) (i32.const 3)))
    (loop $vertices
      (local.set $gxy (v128.load (local.get $g)))
      (local.set $gz (v128.load offset=16 (local.get $g)))
      (local.set $q (local.get $acc))
      (local.set $pa (local.get $w))
      (local.set $a (local.get $mx))
      (loop $xs
        (local.set $wa (f64.load (local.get $pa)))
        (local.set $pb (i32.add (local.get $w) (local.get $wy0)))
        (local.set $b (local.get $my))
        (loop $ys
          (local.set $wab (f64x2.splat (f64.mul (local.get $wa) (f64.load (local.get $pb)))))
          (local.set $pc (i32.add (local.get $w) (local.get $wz0)))
          (local.set $c (local.get $mz))
          (loop $zs
            (local.set $wc (f64x2.mul (local.get $wab) (f64x2.splat (f64.load (local.get $pc)))))
            (v128.store (local.get $q)
              (f64x2.add (v128.load (local.get $q)) (f64x2.mul (local.get $wc) (local.get $gxy))))
            (v128.store offset=16 (local.get $q)
              (f64x2.add (v128.load offset=16 (local.get $q)) (f64x2.mul (local.get $wc) (local.get $gz))))
            (local.set $q (i32.add (local.get $q) (i32.const 32)))
            (local.set $pc (i32.add (local.get $pc) (i32.const 8)))
            (br_if $zs (local.tee $c (i32.sub (local.get $c) (i32.const 1)))))
          (local.set $pb (i32.add (local.get $pb) (i32.const 8)))
          (br_if $ys (local.tee $b (i32.sub (local.get $b) (i32.const 1)))))
        (local.set $pa (i32.add (local.get $pa) (i32.const 8)))
        (br_if $xs (local.tee $a (i32.sub (local.get $a) (i32.const 1)))))
      (local.set $w (i32.add (local.get $w) (local.get $stride)))
      (local.set $g (i32.add (local.get $g) (i32.const 32)))
      (br_if $vertices (local.tee $n (i32.sub (local.get $n) (i32.const 1))))))
)

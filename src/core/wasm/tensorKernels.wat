;; Tensor-contraction kernels for free-form deformation, WebAssembly SIMD (128-bit, f64x2).
;;
;; Only MVP + fixed-width SIMD instructions (no relaxed-simd, no FMA): runs on Node 20 (V8 11.3)
;; and current browsers without flags. Built by scripts/build-wasm.mjs into
;; src/core/wasm/tensorKernelsBinary.ts; the JS wrapper is src/core/wasm/TensorKernels.ts, whose
;; header documents the layouts. In short (all f64, byte pointers, sb = stride in bytes):
;;
;;   weights  wx[a*stride + p]                      (rows of mx, my, mz; dx/dy/dz likewise)
;;   block    block[((a*my + b)*mz + c)*3 + comp]
;;   out      out[comp*stride + p]                  (3 rows, or 12 with derivatives)
;;
;; Every pointer argument is already advanced to the first point of the chunk, so the JS side
;; can split a group into chunks by offsetting pointers (same stride). `n` is the number of
;; points in the chunk: > 0, a multiple of 4 for `contract` and of 2 for
;; `contractWithDerivatives`. mx, my, mz >= 1. All loops are do-while loops that stop on pointer
;; equality, so byte offsets may use the whole unsigned 32-bit range.
;;
;; Contraction order (per point):   e = Σ_c wz[c]·d[a][b][c]      e' = Σ_c dz[c]·d[a][b][c]
;;                                  f = Σ_b wy[b]·e   g = Σ_b dy[b]·e   h = Σ_b wy[b]·e'
;;                                  D = Σ_a wx[a]·f   Ds = Σ_a dx[a]·f  Dt = Σ_a wx[a]·g  Du = Σ_a wx[a]·h
;; The node values are splatted across lanes; lanes are consecutive points.
;;
;; The f64 and f32 variants that differ only in their element type (cubicWeights, finish,
;; finishRows) are written once, as templates that scripts/build-wasm.mjs expands before wabt sees
;; the text (so this file is WAT only after that expansion):
;;   ;; @template NAME P1 P2 ...     the lines up to `;; @end` are the body; {{P1}} in it is a
;;                                   parameter, {{P1:x}} the parameter's value with % replaced by x
;;   ;; @expand NAME v1 | v2 | ...   the body with P1 = v1, ... (each value trimmed; may be empty)
(module
  (import "env" "memory" (memory 1))

  ;; D for n points, 4 points (two f64x2 vectors, "0" = points p,p+1 and "1" = p+2,p+3) per
  ;; iteration of the point loop.
  (func (export "contract")
    (param $n i32) (param $sb i32) (param $mx i32) (param $my i32) (param $mz i32)
    (param $wx i32) (param $wy i32) (param $wz i32) (param $block i32) (param $out i32)
    (local $po i32) (local $nb i32)          ;; point offset in bytes, its end
    (local $ia i32) (local $aEnd i32)        ;; wx row pointer (at the current points), its end
    (local $ib i32) (local $bLen i32) (local $bEnd i32)   ;; wy row pointer, my*sb, its end
    (local $ic i32)                          ;; wz row pointer
    (local $q i32) (local $qLen i32) (local $qEnd i32)    ;; block pointer, mz*24, end of a c run
    (local $s v128) (local $w0 v128) (local $w1 v128)
    (local $e0x v128) (local $e0y v128) (local $e0z v128)
    (local $e1x v128) (local $e1y v128) (local $e1z v128)
    (local $f0x v128) (local $f0y v128) (local $f0z v128)
    (local $f1x v128) (local $f1y v128) (local $f1z v128)
    (local $D0x v128) (local $D0y v128) (local $D0z v128)
    (local $D1x v128) (local $D1y v128) (local $D1z v128)

    (local.set $nb (i32.shl (local.get $n) (i32.const 3)))
    (local.set $bLen (i32.mul (local.get $my) (local.get $sb)))
    (local.set $qLen (i32.mul (local.get $mz) (i32.const 24)))
    (local.set $po (i32.const 0))
    (loop $points
      (local.set $D0x (v128.const f64x2 0 0)) (local.set $D0y (v128.const f64x2 0 0))
      (local.set $D0z (v128.const f64x2 0 0)) (local.set $D1x (v128.const f64x2 0 0))
      (local.set $D1y (v128.const f64x2 0 0)) (local.set $D1z (v128.const f64x2 0 0))
      (local.set $ia (i32.add (local.get $wx) (local.get $po)))
      (local.set $aEnd (i32.add (local.get $ia) (i32.mul (local.get $mx) (local.get $sb))))
      (local.set $q (local.get $block))
      (loop $rowsA
        (local.set $f0x (v128.const f64x2 0 0)) (local.set $f0y (v128.const f64x2 0 0))
        (local.set $f0z (v128.const f64x2 0 0)) (local.set $f1x (v128.const f64x2 0 0))
        (local.set $f1y (v128.const f64x2 0 0)) (local.set $f1z (v128.const f64x2 0 0))
        (local.set $ib (i32.add (local.get $wy) (local.get $po)))
        (local.set $bEnd (i32.add (local.get $ib) (local.get $bLen)))
        (loop $rowsB
          (local.set $e0x (v128.const f64x2 0 0)) (local.set $e0y (v128.const f64x2 0 0))
          (local.set $e0z (v128.const f64x2 0 0)) (local.set $e1x (v128.const f64x2 0 0))
          (local.set $e1y (v128.const f64x2 0 0)) (local.set $e1z (v128.const f64x2 0 0))
          (local.set $ic (i32.add (local.get $wz) (local.get $po)))
          (local.set $qEnd (i32.add (local.get $q) (local.get $qLen)))
          (loop $rowsC
            (local.set $w0 (v128.load (local.get $ic)))
            (local.set $w1 (v128.load offset=16 (local.get $ic)))
            (local.set $s (v128.load64_splat (local.get $q)))
            (local.set $e0x (f64x2.add (local.get $e0x) (f64x2.mul (local.get $w0) (local.get $s))))
            (local.set $e1x (f64x2.add (local.get $e1x) (f64x2.mul (local.get $w1) (local.get $s))))
            (local.set $s (v128.load64_splat offset=8 (local.get $q)))
            (local.set $e0y (f64x2.add (local.get $e0y) (f64x2.mul (local.get $w0) (local.get $s))))
            (local.set $e1y (f64x2.add (local.get $e1y) (f64x2.mul (local.get $w1) (local.get $s))))
            (local.set $s (v128.load64_splat offset=16 (local.get $q)))
            (local.set $e0z (f64x2.add (local.get $e0z) (f64x2.mul (local.get $w0) (local.get $s))))
            (local.set $e1z (f64x2.add (local.get $e1z) (f64x2.mul (local.get $w1) (local.get $s))))
            (local.set $ic (i32.add (local.get $ic) (local.get $sb)))
            (local.set $q (i32.add (local.get $q) (i32.const 24)))
            (br_if $rowsC (i32.ne (local.get $q) (local.get $qEnd))))
          (local.set $w0 (v128.load (local.get $ib)))
          (local.set $w1 (v128.load offset=16 (local.get $ib)))
          (local.set $f0x (f64x2.add (local.get $f0x) (f64x2.mul (local.get $w0) (local.get $e0x))))
          (local.set $f0y (f64x2.add (local.get $f0y) (f64x2.mul (local.get $w0) (local.get $e0y))))
          (local.set $f0z (f64x2.add (local.get $f0z) (f64x2.mul (local.get $w0) (local.get $e0z))))
          (local.set $f1x (f64x2.add (local.get $f1x) (f64x2.mul (local.get $w1) (local.get $e1x))))
          (local.set $f1y (f64x2.add (local.get $f1y) (f64x2.mul (local.get $w1) (local.get $e1y))))
          (local.set $f1z (f64x2.add (local.get $f1z) (f64x2.mul (local.get $w1) (local.get $e1z))))
          (local.set $ib (i32.add (local.get $ib) (local.get $sb)))
          (br_if $rowsB (i32.ne (local.get $ib) (local.get $bEnd))))
        (local.set $w0 (v128.load (local.get $ia)))
        (local.set $w1 (v128.load offset=16 (local.get $ia)))
        (local.set $D0x (f64x2.add (local.get $D0x) (f64x2.mul (local.get $w0) (local.get $f0x))))
        (local.set $D0y (f64x2.add (local.get $D0y) (f64x2.mul (local.get $w0) (local.get $f0y))))
        (local.set $D0z (f64x2.add (local.get $D0z) (f64x2.mul (local.get $w0) (local.get $f0z))))
        (local.set $D1x (f64x2.add (local.get $D1x) (f64x2.mul (local.get $w1) (local.get $f1x))))
        (local.set $D1y (f64x2.add (local.get $D1y) (f64x2.mul (local.get $w1) (local.get $f1y))))
        (local.set $D1z (f64x2.add (local.get $D1z) (f64x2.mul (local.get $w1) (local.get $f1z))))
        (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
        (br_if $rowsA (i32.ne (local.get $ia) (local.get $aEnd))))
      ;; out rows x, y, z at out + po, + sb, + 2 sb
      (local.set $ia (i32.add (local.get $out) (local.get $po)))
      (v128.store (local.get $ia) (local.get $D0x))
      (v128.store offset=16 (local.get $ia) (local.get $D1x))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $D0y))
      (v128.store offset=16 (local.get $ia) (local.get $D1y))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $D0z))
      (v128.store offset=16 (local.get $ia) (local.get $D1z))
      (local.set $po (i32.add (local.get $po) (i32.const 32)))
      (br_if $points (i32.ne (local.get $po) (local.get $nb)))))

  ;; D and its three local derivatives for n points, 2 points (one f64x2) per iteration; with
  ;; 4 points the inner loop alone would need more than the 16 vector registers of x64.
  (func (export "contractWithDerivatives")
    (param $n i32) (param $sb i32) (param $mx i32) (param $my i32) (param $mz i32)
    (param $wx i32) (param $wy i32) (param $wz i32)
    (param $dx i32) (param $dy i32) (param $dz i32) (param $block i32) (param $out i32)
    (local $po i32) (local $nb i32)
    (local $ia i32) (local $aEnd i32) (local $ib i32) (local $bLen i32) (local $bEnd i32)
    (local $ic i32) (local $q i32) (local $qLen i32) (local $qEnd i32)
    (local $dxOff i32) (local $dyOff i32) (local $dzOff i32)   ;; dx - wx, dy - wy, dz - wz
    (local $s v128) (local $w v128) (local $dw v128)
    (local $ex v128) (local $ey v128) (local $ez v128)         ;; Σ_c wz·d
    (local $px v128) (local $py v128) (local $pz v128)         ;; Σ_c dz·d  (e')
    (local $fx v128) (local $fy v128) (local $fz v128)         ;; Σ_b wy·e
    (local $gx v128) (local $gy v128) (local $gz v128)         ;; Σ_b dy·e
    (local $hx v128) (local $hy v128) (local $hz v128)         ;; Σ_b wy·e'
    (local $Dx v128) (local $Dy v128) (local $Dz v128)
    (local $Sx v128) (local $Sy v128) (local $Sz v128)         ;; ∂D/∂s
    (local $Tx v128) (local $Ty v128) (local $Tz v128)         ;; ∂D/∂t
    (local $Ux v128) (local $Uy v128) (local $Uz v128)         ;; ∂D/∂u

    (local.set $nb (i32.shl (local.get $n) (i32.const 3)))
    (local.set $bLen (i32.mul (local.get $my) (local.get $sb)))
    (local.set $qLen (i32.mul (local.get $mz) (i32.const 24)))
    (local.set $dxOff (i32.sub (local.get $dx) (local.get $wx)))
    (local.set $dyOff (i32.sub (local.get $dy) (local.get $wy)))
    (local.set $dzOff (i32.sub (local.get $dz) (local.get $wz)))
    (local.set $po (i32.const 0))
    (loop $points
      (local.set $Dx (v128.const f64x2 0 0)) (local.set $Dy (v128.const f64x2 0 0))
      (local.set $Dz (v128.const f64x2 0 0)) (local.set $Sx (v128.const f64x2 0 0))
      (local.set $Sy (v128.const f64x2 0 0)) (local.set $Sz (v128.const f64x2 0 0))
      (local.set $Tx (v128.const f64x2 0 0)) (local.set $Ty (v128.const f64x2 0 0))
      (local.set $Tz (v128.const f64x2 0 0)) (local.set $Ux (v128.const f64x2 0 0))
      (local.set $Uy (v128.const f64x2 0 0)) (local.set $Uz (v128.const f64x2 0 0))
      (local.set $ia (i32.add (local.get $wx) (local.get $po)))
      (local.set $aEnd (i32.add (local.get $ia) (i32.mul (local.get $mx) (local.get $sb))))
      (local.set $q (local.get $block))
      (loop $rowsA
        (local.set $fx (v128.const f64x2 0 0)) (local.set $fy (v128.const f64x2 0 0))
        (local.set $fz (v128.const f64x2 0 0)) (local.set $gx (v128.const f64x2 0 0))
        (local.set $gy (v128.const f64x2 0 0)) (local.set $gz (v128.const f64x2 0 0))
        (local.set $hx (v128.const f64x2 0 0)) (local.set $hy (v128.const f64x2 0 0))
        (local.set $hz (v128.const f64x2 0 0))
        (local.set $ib (i32.add (local.get $wy) (local.get $po)))
        (local.set $bEnd (i32.add (local.get $ib) (local.get $bLen)))
        (loop $rowsB
          (local.set $ex (v128.const f64x2 0 0)) (local.set $ey (v128.const f64x2 0 0))
          (local.set $ez (v128.const f64x2 0 0)) (local.set $px (v128.const f64x2 0 0))
          (local.set $py (v128.const f64x2 0 0)) (local.set $pz (v128.const f64x2 0 0))
          (local.set $ic (i32.add (local.get $wz) (local.get $po)))
          (local.set $qEnd (i32.add (local.get $q) (local.get $qLen)))
          (loop $rowsC
            (local.set $w (v128.load (local.get $ic)))
            (local.set $dw (v128.load (i32.add (local.get $ic) (local.get $dzOff))))
            (local.set $s (v128.load64_splat (local.get $q)))
            (local.set $ex (f64x2.add (local.get $ex) (f64x2.mul (local.get $w) (local.get $s))))
            (local.set $px (f64x2.add (local.get $px) (f64x2.mul (local.get $dw) (local.get $s))))
            (local.set $s (v128.load64_splat offset=8 (local.get $q)))
            (local.set $ey (f64x2.add (local.get $ey) (f64x2.mul (local.get $w) (local.get $s))))
            (local.set $py (f64x2.add (local.get $py) (f64x2.mul (local.get $dw) (local.get $s))))
            (local.set $s (v128.load64_splat offset=16 (local.get $q)))
            (local.set $ez (f64x2.add (local.get $ez) (f64x2.mul (local.get $w) (local.get $s))))
            (local.set $pz (f64x2.add (local.get $pz) (f64x2.mul (local.get $dw) (local.get $s))))
            (local.set $ic (i32.add (local.get $ic) (local.get $sb)))
            (local.set $q (i32.add (local.get $q) (i32.const 24)))
            (br_if $rowsC (i32.ne (local.get $q) (local.get $qEnd))))
          (local.set $w (v128.load (local.get $ib)))
          (local.set $dw (v128.load (i32.add (local.get $ib) (local.get $dyOff))))
          (local.set $fx (f64x2.add (local.get $fx) (f64x2.mul (local.get $w) (local.get $ex))))
          (local.set $fy (f64x2.add (local.get $fy) (f64x2.mul (local.get $w) (local.get $ey))))
          (local.set $fz (f64x2.add (local.get $fz) (f64x2.mul (local.get $w) (local.get $ez))))
          (local.set $gx (f64x2.add (local.get $gx) (f64x2.mul (local.get $dw) (local.get $ex))))
          (local.set $gy (f64x2.add (local.get $gy) (f64x2.mul (local.get $dw) (local.get $ey))))
          (local.set $gz (f64x2.add (local.get $gz) (f64x2.mul (local.get $dw) (local.get $ez))))
          (local.set $hx (f64x2.add (local.get $hx) (f64x2.mul (local.get $w) (local.get $px))))
          (local.set $hy (f64x2.add (local.get $hy) (f64x2.mul (local.get $w) (local.get $py))))
          (local.set $hz (f64x2.add (local.get $hz) (f64x2.mul (local.get $w) (local.get $pz))))
          (local.set $ib (i32.add (local.get $ib) (local.get $sb)))
          (br_if $rowsB (i32.ne (local.get $ib) (local.get $bEnd))))
        (local.set $w (v128.load (local.get $ia)))
        (local.set $dw (v128.load (i32.add (local.get $ia) (local.get $dxOff))))
        (local.set $Dx (f64x2.add (local.get $Dx) (f64x2.mul (local.get $w) (local.get $fx))))
        (local.set $Dy (f64x2.add (local.get $Dy) (f64x2.mul (local.get $w) (local.get $fy))))
        (local.set $Dz (f64x2.add (local.get $Dz) (f64x2.mul (local.get $w) (local.get $fz))))
        (local.set $Sx (f64x2.add (local.get $Sx) (f64x2.mul (local.get $dw) (local.get $fx))))
        (local.set $Sy (f64x2.add (local.get $Sy) (f64x2.mul (local.get $dw) (local.get $fy))))
        (local.set $Sz (f64x2.add (local.get $Sz) (f64x2.mul (local.get $dw) (local.get $fz))))
        (local.set $Tx (f64x2.add (local.get $Tx) (f64x2.mul (local.get $w) (local.get $gx))))
        (local.set $Ty (f64x2.add (local.get $Ty) (f64x2.mul (local.get $w) (local.get $gy))))
        (local.set $Tz (f64x2.add (local.get $Tz) (f64x2.mul (local.get $w) (local.get $gz))))
        (local.set $Ux (f64x2.add (local.get $Ux) (f64x2.mul (local.get $w) (local.get $hx))))
        (local.set $Uy (f64x2.add (local.get $Uy) (f64x2.mul (local.get $w) (local.get $hy))))
        (local.set $Uz (f64x2.add (local.get $Uz) (f64x2.mul (local.get $w) (local.get $hz))))
        (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
        (br_if $rowsA (i32.ne (local.get $ia) (local.get $aEnd))))
      ;; 12 out rows: D (x,y,z), ∂D/∂s, ∂D/∂t, ∂D/∂u, one stride apart
      (local.set $ia (i32.add (local.get $out) (local.get $po)))
      (v128.store (local.get $ia) (local.get $Dx))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Dy))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Dz))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Sx))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Sy))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Sz))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Tx))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Ty))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Tz))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Ux))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Uy))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Uz))
      (local.set $po (i32.add (local.get $po) (i32.const 16)))
      (br_if $points (i32.ne (local.get $po) (local.get $nb)))))

  ;; Cubic per-axis weights of n points (n even, > 0) from their coordinates, 2 points per
  ;; iteration: coord[p] (f64, contiguous) → w row a at w + a*sb + 8p (a = 0..3), and the
  ;; derivatives d/ds likewise at d (skipped when d = 0).
  ;;   kind 0: Bernstein with 4 points: s clamped to [0,1] (derivatives 0 where it was clamped)
  ;;   kind 1: uniform cubic B-spline at f = frac(s·last)   (derivatives scaled by last = n−1)
  ;;   kind 2: Catmull–Rom at f = frac(s·last)
  ;; The same closed forms as AxisBasis.evalStrided, so the two agree to rounding: the divisions
  ;; are multiplications by the reciprocal (no divpd in the loop), exact for the /2 of Catmull–Rom,
  ;; within an ulp for the /6 of the B-spline.
  ;; @template cubicWeights P LANE STORE ROUND
  (func (export "cubicWeights{{P}}")
    (param $kind i32) (param $n i32) (param $last f64) (param $coord i32)
    (param $w i32) (param $d i32) (param $sb i32)
    (local $p i32) (local $end i32) (local $wp i32) (local $dp i32)
    (local $x v128) (local $s v128) (local $r v128) (local $flat v128) (local $L v128)
    (local $f v128) (local $g v128) (local $f2 v128) (local $f3 v128)
    (local $w0 v128) (local $w1 v128) (local $w2 v128) (local $w3 v128)
    (local $d0 v128) (local $d1 v128) (local $d2 v128) (local $d3 v128)
    (local.set $L (f64x2.splat (local.get $last)))
    (local.set $end (i32.shl (local.get $n) (i32.const 3)))
    (local.set $p (i32.const 0))
    (loop $points
      (local.set $x (v128.load (i32.add (local.get $coord) (local.get $p))))
      (if (i32.eqz (local.get $kind))
        (then
          ;; pmax/pmin (one maxpd/minpd on x64; min/max need NaN fix-ups): the same clamp for the
          ;; finite coordinates the binding checks, −0 included (pmax(−0, 0) = −0, as in JS)
          (local.set $s (f64x2.pmin (f64x2.pmax (local.get $x) (v128.const f64x2 0 0)) (v128.const f64x2 1 1)))
          (local.set $flat (f64x2.ne (local.get $x) (local.get $s)))
          (local.set $r (f64x2.sub (v128.const f64x2 1 1) (local.get $s)))
          (local.set $f2 (f64x2.mul (local.get $s) (local.get $s)))
          (local.set $g (f64x2.mul (local.get $r) (local.get $r)))
          (local.set $w0 (f64x2.mul (local.get $g) (local.get $r)))
          (local.set $w1 (f64x2.mul (v128.const f64x2 3 3) (f64x2.mul (local.get $s) (local.get $g))))
          (local.set $w2 (f64x2.mul (v128.const f64x2 3 3) (f64x2.mul (local.get $f2) (local.get $r))))
          (local.set $w3 (f64x2.mul (local.get $f2) (local.get $s)))
          ;; -3r², 3r(r − 2s), 3s(2r − s), 3s², zeroed where s was clamped
          (local.set $d0 (v128.andnot (f64x2.mul (v128.const f64x2 -3 -3) (local.get $g)) (local.get $flat)))
          (local.set $d1 (v128.andnot (f64x2.mul (v128.const f64x2 3 3) (f64x2.mul (local.get $r)
            (f64x2.sub (local.get $r) (f64x2.add (local.get $s) (local.get $s))))) (local.get $flat)))
          (local.set $d2 (v128.andnot (f64x2.mul (v128.const f64x2 3 3) (f64x2.mul (local.get $s)
            (f64x2.sub (f64x2.add (local.get $r) (local.get $r)) (local.get $s)))) (local.get $flat)))
          (local.set $d3 (v128.andnot (f64x2.mul (v128.const f64x2 3 3) (local.get $f2)) (local.get $flat))))
        (else
          (local.set $x (f64x2.mul (local.get $x) (local.get $L)))
          (local.set $f (f64x2.sub (local.get $x) (f64x2.floor (local.get $x))))
          (local.set $f2 (f64x2.mul (local.get $f) (local.get $f)))
          (local.set $f3 (f64x2.mul (local.get $f2) (local.get $f)))
          (if (i32.eq (local.get $kind) (i32.const 1))
            (then
              (local.set $g (f64x2.sub (v128.const f64x2 1 1) (local.get $f)))
              ;; (1−f)³/6, (3f³ − 6f² + 4)/6, (−3f³ + 3f² + 3f + 1)/6, f³/6
              (local.set $w0 (f64x2.mul (f64x2.mul (f64x2.mul (local.get $g) (local.get $g)) (local.get $g)) (v128.const f64x2 0x1.5555555555555p-3 0x1.5555555555555p-3)))
              (local.set $w1 (f64x2.mul (f64x2.add (f64x2.sub (f64x2.mul (v128.const f64x2 3 3) (local.get $f3))
                (f64x2.mul (v128.const f64x2 6 6) (local.get $f2))) (v128.const f64x2 4 4)) (v128.const f64x2 0x1.5555555555555p-3 0x1.5555555555555p-3)))
              (local.set $w2 (f64x2.mul (f64x2.add (f64x2.add (f64x2.add (f64x2.mul (v128.const f64x2 -3 -3) (local.get $f3))
                (f64x2.mul (v128.const f64x2 3 3) (local.get $f2))) (f64x2.mul (v128.const f64x2 3 3) (local.get $f)))
                (v128.const f64x2 1 1)) (v128.const f64x2 0x1.5555555555555p-3 0x1.5555555555555p-3)))
              (local.set $w3 (f64x2.mul (local.get $f3) (v128.const f64x2 0x1.5555555555555p-3 0x1.5555555555555p-3)))
              ;; −½(1−f)², 1.5f² − 2f, −1.5f² + f + ½, ½f², times last
              (local.set $d0 (f64x2.mul (f64x2.mul (v128.const f64x2 -0.5 -0.5) (f64x2.mul (local.get $g) (local.get $g))) (local.get $L)))
              (local.set $d1 (f64x2.mul (f64x2.sub (f64x2.mul (v128.const f64x2 1.5 1.5) (local.get $f2))
                (f64x2.add (local.get $f) (local.get $f))) (local.get $L)))
              (local.set $d2 (f64x2.mul (f64x2.add (f64x2.add (f64x2.mul (v128.const f64x2 -1.5 -1.5) (local.get $f2))
                (local.get $f)) (v128.const f64x2 0.5 0.5)) (local.get $L)))
              (local.set $d3 (f64x2.mul (f64x2.mul (v128.const f64x2 0.5 0.5) (local.get $f2)) (local.get $L))))
            (else
              ;; (−f³ + 2f² − f)/2, (3f³ − 5f² + 2)/2, (−3f³ + 4f² + f)/2, (f³ − f²)/2
              (local.set $w0 (f64x2.mul (f64x2.sub (f64x2.add (f64x2.neg (local.get $f3))
                (f64x2.mul (v128.const f64x2 2 2) (local.get $f2))) (local.get $f)) (v128.const f64x2 0.5 0.5)))
              (local.set $w1 (f64x2.mul (f64x2.add (f64x2.sub (f64x2.mul (v128.const f64x2 3 3) (local.get $f3))
                (f64x2.mul (v128.const f64x2 5 5) (local.get $f2))) (v128.const f64x2 2 2)) (v128.const f64x2 0.5 0.5)))
              (local.set $w2 (f64x2.mul (f64x2.add (f64x2.add (f64x2.mul (v128.const f64x2 -3 -3) (local.get $f3))
                (f64x2.mul (v128.const f64x2 4 4) (local.get $f2))) (local.get $f)) (v128.const f64x2 0.5 0.5)))
              (local.set $w3 (f64x2.mul (f64x2.sub (local.get $f3) (local.get $f2)) (v128.const f64x2 0.5 0.5)))
              ;; (−3f² + 4f − 1)/2, (9f² − 10f)/2, (−9f² + 8f + 1)/2, (3f² − 2f)/2, times last
              (local.set $d0 (f64x2.mul (f64x2.mul (f64x2.sub (f64x2.add (f64x2.mul (v128.const f64x2 -3 -3) (local.get $f2))
                (f64x2.mul (v128.const f64x2 4 4) (local.get $f))) (v128.const f64x2 1 1)) (v128.const f64x2 0.5 0.5)) (local.get $L)))
              (local.set $d1 (f64x2.mul (f64x2.mul (f64x2.sub (f64x2.mul (v128.const f64x2 9 9) (local.get $f2))
                (f64x2.mul (v128.const f64x2 10 10) (local.get $f))) (v128.const f64x2 0.5 0.5)) (local.get $L)))
              (local.set $d2 (f64x2.mul (f64x2.mul (f64x2.add (f64x2.add (f64x2.mul (v128.const f64x2 -9 -9) (local.get $f2))
                (f64x2.mul (v128.const f64x2 8 8) (local.get $f))) (v128.const f64x2 1 1)) (v128.const f64x2 0.5 0.5)) (local.get $L)))
              (local.set $d3 (f64x2.mul (f64x2.mul (f64x2.sub (f64x2.mul (v128.const f64x2 3 3) (local.get $f2))
                (f64x2.add (local.get $f) (local.get $f))) (v128.const f64x2 0.5 0.5)) (local.get $L)))))))
      (local.set $wp (i32.add (local.get $w) {{LANE}}))
      ({{STORE}} (local.get $wp) {{ROUND:(local.get $w0)}})
      (local.set $wp (i32.add (local.get $wp) (local.get $sb)))
      ({{STORE}} (local.get $wp) {{ROUND:(local.get $w1)}})
      (local.set $wp (i32.add (local.get $wp) (local.get $sb)))
      ({{STORE}} (local.get $wp) {{ROUND:(local.get $w2)}})
      (local.set $wp (i32.add (local.get $wp) (local.get $sb)))
      ({{STORE}} (local.get $wp) {{ROUND:(local.get $w3)}})
      (if (local.get $d)
        (then
          (local.set $dp (i32.add (local.get $d) {{LANE}}))
          ({{STORE}} (local.get $dp) {{ROUND:(local.get $d0)}})
          (local.set $dp (i32.add (local.get $dp) (local.get $sb)))
          ({{STORE}} (local.get $dp) {{ROUND:(local.get $d1)}})
          (local.set $dp (i32.add (local.get $dp) (local.get $sb)))
          ({{STORE}} (local.get $dp) {{ROUND:(local.get $d2)}})
          (local.set $dp (i32.add (local.get $dp) (local.get $sb)))
          ({{STORE}} (local.get $dp) {{ROUND:(local.get $d3)}})))
      (local.set $p (i32.add (local.get $p) (i32.const 16)))
      (br_if $points (i32.lt_u (local.get $p) (local.get $end)))))
  ;; @end
  ;; @expand cubicWeights  | (local.get $p) | v128.store | %

  ;; Positions of n points (n > 0) into a float32 xyz array, scattered by an index list:
  ;;   dst[3·index[e] + comp] = f32(rest[comp·rsb + 8e] + out[comp·osb + 8e]),  e in 0..n-1
  ;; rest: 3 f64 rows rsb bytes apart, out: 3 f64 rows osb bytes apart (both already advanced to
  ;; the chunk's first point), index: i32 per point, dst: the f32 array (12 bytes per point).
  ;; An index ≥ count traps (unreachable) instead of writing outside the `count` points.
  ;; @template finish P OUT_AT OUT_LOAD
  (func (export "finish{{P}}")
    (param $n i32) (param $rest i32) (param $rsb i32) (param $out i32) (param $osb i32)
    (param $index i32) (param $dst i32) (param $count i32)
    (local $e i32) (local $end i32) (local $i i32) (local $d i32) (local $r i32) (local $o i32)
    (local.set $end (i32.shl (local.get $n) (i32.const 3)))
    (local.set $e (i32.const 0))
    (loop $points
      (local.set $i (i32.load (local.get $index)))
      (if (i32.ge_u (local.get $i) (local.get $count)) (then unreachable))
      (local.set $d (i32.add (local.get $dst) (i32.mul (local.get $i) (i32.const 12))))
      (local.set $r (i32.add (local.get $rest) (local.get $e)))
      (local.set $o (i32.add (local.get $out) {{OUT_AT}}))
      (f32.store (local.get $d) (f32.demote_f64 (f64.add (f64.load (local.get $r)) {{OUT_LOAD}})))
      (local.set $r (i32.add (local.get $r) (local.get $rsb)))
      (local.set $o (i32.add (local.get $o) (local.get $osb)))
      (f32.store offset=4 (local.get $d) (f32.demote_f64 (f64.add (f64.load (local.get $r)) {{OUT_LOAD}})))
      (local.set $r (i32.add (local.get $r) (local.get $rsb)))
      (local.set $o (i32.add (local.get $o) (local.get $osb)))
      (f32.store offset=8 (local.get $d) (f32.demote_f64 (f64.add (f64.load (local.get $r)) {{OUT_LOAD}})))
      (local.set $index (i32.add (local.get $index) (i32.const 4)))
      (local.set $e (i32.add (local.get $e) (i32.const 8)))
      (br_if $points (i32.ne (local.get $e) (local.get $end)))))
  ;; @end
  ;; @expand finish  | (local.get $e) | (f64.load (local.get $o))

  ;; Gather of n float32 xyz triples (n > 0): dst[3i + comp] = src[3·map[i] + comp], i in 0..n-1;
  ;; a map entry ≥ rows traps. Sequential writes, scattered reads (missed loads overlap, missed
  ;; stores queue), for point rows in an order far from the targets'.
  (func (export "gather")
    (param $n i32) (param $map i32) (param $src i32) (param $dst i32) (param $rows i32)
    (local $end i32) (local $i i32) (local $a i32)
    (local.set $end (i32.add (local.get $dst) (i32.mul (local.get $n) (i32.const 12))))
    (loop $points
      (local.set $i (i32.load (local.get $map)))
      (if (i32.ge_u (local.get $i) (local.get $rows)) (then unreachable))
      (local.set $a (i32.add (local.get $src) (i32.mul (local.get $i) (i32.const 12))))
      (i64.store (local.get $dst) (i64.load (local.get $a)))
      (f32.store offset=8 (local.get $dst) (f32.load offset=8 (local.get $a)))
      (local.set $map (i32.add (local.get $map) (i32.const 4)))
      (local.set $dst (i32.add (local.get $dst) (i32.const 12)))
      (br_if $points (i32.ne (local.get $dst) (local.get $end)))))

  ;; `finish` into consecutive triples: dst[3e + comp] = f32(rest[comp·rsb + 8e] + out[comp·osb + 8e]).
  ;; @template finishRows P OUT_AT OUT_LOAD
  (func (export "finishRows{{P}}")
    (param $n i32) (param $rest i32) (param $rsb i32) (param $out i32) (param $osb i32) (param $dst i32)
    (local $e i32) (local $end i32) (local $r i32) (local $o i32)
    (local.set $end (i32.shl (local.get $n) (i32.const 3)))
    (local.set $e (i32.const 0))
    (loop $points
      (local.set $r (i32.add (local.get $rest) (local.get $e)))
      (local.set $o (i32.add (local.get $out) {{OUT_AT}}))
      (f32.store (local.get $dst) (f32.demote_f64 (f64.add (f64.load (local.get $r)) {{OUT_LOAD}})))
      (local.set $r (i32.add (local.get $r) (local.get $rsb)))
      (local.set $o (i32.add (local.get $o) (local.get $osb)))
      (f32.store offset=4 (local.get $dst) (f32.demote_f64 (f64.add (f64.load (local.get $r)) {{OUT_LOAD}})))
      (local.set $r (i32.add (local.get $r) (local.get $rsb)))
      (local.set $o (i32.add (local.get $o) (local.get $osb)))
      (f32.store offset=8 (local.get $dst) (f32.demote_f64 (f64.add (f64.load (local.get $r)) {{OUT_LOAD}})))
      (local.set $dst (i32.add (local.get $dst) (i32.const 12)))
      (local.set $e (i32.add (local.get $e) (i32.const 8)))
      (br_if $points (i32.ne (local.get $e) (local.get $end)))))
  ;; @end
  ;; @expand finishRows  | (local.get $e) | (f64.load (local.get $o))

;; ---------------------------------------------------------------------------------------------
;; Float32 variants, for full evaluations into float32 targets (the editor's buffers): the same
;; layouts with f32 elements (rows stride·4 bytes apart, block[((a*my + b)*mz + c)*3 + comp] f32),
;; twice the points per vector. Each f32 result is rounded once per multiply and once per add
;; (no FMA), so the plain-JS twin with Math.fround after every operation agrees to the bit.

  ;; D for n points (n > 0, a multiple of 8), 8 points (two f32x4 vectors, "0" = points p..p+3,
  ;; "1" = p+4..p+7) per iteration; otherwise `contract` with f32 lanes.
  (func (export "contract32")
    (param $n i32) (param $sb i32) (param $mx i32) (param $my i32) (param $mz i32)
    (param $wx i32) (param $wy i32) (param $wz i32) (param $block i32) (param $out i32)
    (local $po i32) (local $nb i32)
    (local $ia i32) (local $aEnd i32)
    (local $ib i32) (local $bLen i32) (local $bEnd i32)
    (local $ic i32)
    (local $q i32) (local $qLen i32) (local $qEnd i32)
    (local $s v128) (local $w0 v128) (local $w1 v128)
    (local $e0x v128) (local $e0y v128) (local $e0z v128)
    (local $e1x v128) (local $e1y v128) (local $e1z v128)
    (local $f0x v128) (local $f0y v128) (local $f0z v128)
    (local $f1x v128) (local $f1y v128) (local $f1z v128)
    (local $D0x v128) (local $D0y v128) (local $D0z v128)
    (local $D1x v128) (local $D1y v128) (local $D1z v128)

    (local.set $nb (i32.shl (local.get $n) (i32.const 2)))
    (local.set $bLen (i32.mul (local.get $my) (local.get $sb)))
    (local.set $qLen (i32.mul (local.get $mz) (i32.const 12)))
    (local.set $po (i32.const 0))
    (loop $points
      (local.set $D0x (v128.const f32x4 0 0 0 0)) (local.set $D0y (v128.const f32x4 0 0 0 0))
      (local.set $D0z (v128.const f32x4 0 0 0 0)) (local.set $D1x (v128.const f32x4 0 0 0 0))
      (local.set $D1y (v128.const f32x4 0 0 0 0)) (local.set $D1z (v128.const f32x4 0 0 0 0))
      (local.set $ia (i32.add (local.get $wx) (local.get $po)))
      (local.set $aEnd (i32.add (local.get $ia) (i32.mul (local.get $mx) (local.get $sb))))
      (local.set $q (local.get $block))
      (loop $rowsA
        (local.set $f0x (v128.const f32x4 0 0 0 0)) (local.set $f0y (v128.const f32x4 0 0 0 0))
        (local.set $f0z (v128.const f32x4 0 0 0 0)) (local.set $f1x (v128.const f32x4 0 0 0 0))
        (local.set $f1y (v128.const f32x4 0 0 0 0)) (local.set $f1z (v128.const f32x4 0 0 0 0))
        (local.set $ib (i32.add (local.get $wy) (local.get $po)))
        (local.set $bEnd (i32.add (local.get $ib) (local.get $bLen)))
        (loop $rowsB
          (local.set $e0x (v128.const f32x4 0 0 0 0)) (local.set $e0y (v128.const f32x4 0 0 0 0))
          (local.set $e0z (v128.const f32x4 0 0 0 0)) (local.set $e1x (v128.const f32x4 0 0 0 0))
          (local.set $e1y (v128.const f32x4 0 0 0 0)) (local.set $e1z (v128.const f32x4 0 0 0 0))
          (local.set $ic (i32.add (local.get $wz) (local.get $po)))
          (local.set $qEnd (i32.add (local.get $q) (local.get $qLen)))
          (loop $rowsC
            (local.set $w0 (v128.load (local.get $ic)))
            (local.set $w1 (v128.load offset=16 (local.get $ic)))
            (local.set $s (v128.load32_splat (local.get $q)))
            (local.set $e0x (f32x4.add (local.get $e0x) (f32x4.mul (local.get $w0) (local.get $s))))
            (local.set $e1x (f32x4.add (local.get $e1x) (f32x4.mul (local.get $w1) (local.get $s))))
            (local.set $s (v128.load32_splat offset=4 (local.get $q)))
            (local.set $e0y (f32x4.add (local.get $e0y) (f32x4.mul (local.get $w0) (local.get $s))))
            (local.set $e1y (f32x4.add (local.get $e1y) (f32x4.mul (local.get $w1) (local.get $s))))
            (local.set $s (v128.load32_splat offset=8 (local.get $q)))
            (local.set $e0z (f32x4.add (local.get $e0z) (f32x4.mul (local.get $w0) (local.get $s))))
            (local.set $e1z (f32x4.add (local.get $e1z) (f32x4.mul (local.get $w1) (local.get $s))))
            (local.set $ic (i32.add (local.get $ic) (local.get $sb)))
            (local.set $q (i32.add (local.get $q) (i32.const 12)))
            (br_if $rowsC (i32.ne (local.get $q) (local.get $qEnd))))
          (local.set $w0 (v128.load (local.get $ib)))
          (local.set $w1 (v128.load offset=16 (local.get $ib)))
          (local.set $f0x (f32x4.add (local.get $f0x) (f32x4.mul (local.get $w0) (local.get $e0x))))
          (local.set $f0y (f32x4.add (local.get $f0y) (f32x4.mul (local.get $w0) (local.get $e0y))))
          (local.set $f0z (f32x4.add (local.get $f0z) (f32x4.mul (local.get $w0) (local.get $e0z))))
          (local.set $f1x (f32x4.add (local.get $f1x) (f32x4.mul (local.get $w1) (local.get $e1x))))
          (local.set $f1y (f32x4.add (local.get $f1y) (f32x4.mul (local.get $w1) (local.get $e1y))))
          (local.set $f1z (f32x4.add (local.get $f1z) (f32x4.mul (local.get $w1) (local.get $e1z))))
          (local.set $ib (i32.add (local.get $ib) (local.get $sb)))
          (br_if $rowsB (i32.ne (local.get $ib) (local.get $bEnd))))
        (local.set $w0 (v128.load (local.get $ia)))
        (local.set $w1 (v128.load offset=16 (local.get $ia)))
        (local.set $D0x (f32x4.add (local.get $D0x) (f32x4.mul (local.get $w0) (local.get $f0x))))
        (local.set $D0y (f32x4.add (local.get $D0y) (f32x4.mul (local.get $w0) (local.get $f0y))))
        (local.set $D0z (f32x4.add (local.get $D0z) (f32x4.mul (local.get $w0) (local.get $f0z))))
        (local.set $D1x (f32x4.add (local.get $D1x) (f32x4.mul (local.get $w1) (local.get $f1x))))
        (local.set $D1y (f32x4.add (local.get $D1y) (f32x4.mul (local.get $w1) (local.get $f1y))))
        (local.set $D1z (f32x4.add (local.get $D1z) (f32x4.mul (local.get $w1) (local.get $f1z))))
        (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
        (br_if $rowsA (i32.ne (local.get $ia) (local.get $aEnd))))
      (local.set $ia (i32.add (local.get $out) (local.get $po)))
      (v128.store (local.get $ia) (local.get $D0x))
      (v128.store offset=16 (local.get $ia) (local.get $D1x))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $D0y))
      (v128.store offset=16 (local.get $ia) (local.get $D1y))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $D0z))
      (v128.store offset=16 (local.get $ia) (local.get $D1z))
      (local.set $po (i32.add (local.get $po) (i32.const 32)))
      (br_if $points (i32.ne (local.get $po) (local.get $nb)))))

  ;; f64 rows to f32 rows (rounded to nearest): dst[r·dsb + 4p] = f32(src[r·ssb + 8p]) for
  ;; r in 0..rows-1 (rows > 0) and p in 0..n-1 (n > 0, a multiple of 4).
  (func (export "demoteRows")
    (param $rows i32) (param $n i32) (param $src i32) (param $ssb i32) (param $dst i32) (param $dsb i32)
    (local $r i32) (local $p i32) (local $end i32)
    (local.set $end (i32.shl (local.get $n) (i32.const 2)))
    (local.set $r (i32.const 0))
    (loop $rows
      (local.set $p (i32.const 0))
      (loop $points
        (v128.store (i32.add (local.get $dst) (local.get $p))
          (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23
            (f32x4.demote_f64x2_zero (v128.load (i32.add (local.get $src) (i32.shl (local.get $p) (i32.const 1)))))
            (f32x4.demote_f64x2_zero (v128.load offset=16 (i32.add (local.get $src) (i32.shl (local.get $p) (i32.const 1)))))))
        (local.set $p (i32.add (local.get $p) (i32.const 16)))
        (br_if $points (i32.ne (local.get $p) (local.get $end))))
      (local.set $src (i32.add (local.get $src) (local.get $ssb)))
      (local.set $dst (i32.add (local.get $dst) (local.get $dsb)))
      (local.set $r (i32.add (local.get $r) (i32.const 1)))
      (br_if $rows (i32.ne (local.get $r) (local.get $rows)))))

  ;; `finish` from f32 out rows (osb = their stride in bytes, 4 per point): the sum is taken in f64,
  ;;   dst[3·index[e] + comp] = f32(rest[comp·rsb + 8e] + f64(out[comp·osb + 4e]))
  ;; @expand finish 32 | (i32.shr_u (local.get $e) (i32.const 1)) | (f64.promote_f32 (f32.load (local.get $o)))

  ;; `finish32` into consecutive triples: dst[3e + comp] = f32(rest[comp·rsb + 8e] + f64(out[comp·osb + 4e])).
  ;; @expand finishRows 32 | (i32.shr_u (local.get $e) (i32.const 1)) | (f64.promote_f32 (f32.load (local.get $o)))

  ;; `cubicWeights` into f32 rows: the same f64 arithmetic, each weight (and derivative) rounded
  ;; to nearest f32 and stored at w + a*sb + 4p (d likewise; sb the f32 rows' stride in bytes).
  ;; @expand cubicWeights 32 | (i32.shr_u (local.get $p) (i32.const 1)) | v128.store64_lane 0 | (f32x4.demote_f64x2_zero %)

  ;; Bernstein weights of degree deg (deg+1 rows) for n points (n even, > 0), 2 per iteration,
  ;; computed in f64 exactly as AxisBasis.eval does — s clamped to [0,1], r = 1 − s,
  ;; w[a] = (C[a]·s^a)·r^(deg−a) with the powers by repeated multiplication — then rounded into f32
  ;; rows: w + a*wsb + 4p, where weights under 2^-36 are stored as 0: a product of three weights
  ;; and a node value over 2^-18 then stays above 2^-126, the smallest normal f32 (no denormals in
  ;; contract32, which x64 computes slowly: points near a corner of a high-degree lattice ran up to
  ;; 2× slower), and what is dropped is below 2^-36 relative, far under float32 rounding.
  ;; binom: C[0..deg] (f64); tmp: deg+1 f64 rows tsb bytes apart (scratch for r^(deg−a));
  ;; coord: f64, contiguous.
  (func (export "bernsteinWeights32")
    (param $deg i32) (param $n i32) (param $coord i32) (param $binom i32)
    (param $tmp i32) (param $tsb i32) (param $w i32) (param $wsb i32)
    (local $p i32) (local $end i32) (local $k i32) (local $t i32) (local $o i32) (local $c i32)
    (local $s v128) (local $r v128) (local $pw v128) (local $v v128)
    (local.set $end (i32.shl (local.get $n) (i32.const 3)))
    (local.set $p (i32.const 0))
    (loop $points
      (local.set $s (f64x2.pmin (f64x2.pmax (v128.load (i32.add (local.get $coord) (local.get $p)))
        (v128.const f64x2 0 0)) (v128.const f64x2 1 1)))
      (local.set $r (f64x2.sub (v128.const f64x2 1 1) (local.get $s)))
      ;; tmp row a = r^(deg−a), from a = deg down to 0
      (local.set $t (i32.add (i32.add (local.get $tmp) (local.get $p)) (i32.mul (local.get $deg) (local.get $tsb))))
      (local.set $pw (v128.const f64x2 1 1))
      (local.set $k (i32.add (local.get $deg) (i32.const 1)))
      (loop $down
        (v128.store (local.get $t) (local.get $pw))
        (local.set $pw (f64x2.mul (local.get $pw) (local.get $r)))
        (local.set $t (i32.sub (local.get $t) (local.get $tsb)))
        (local.set $k (i32.sub (local.get $k) (i32.const 1)))
        (br_if $down (local.get $k)))
      ;; w row a = (C[a]·s^a)·r^(deg−a)
      (local.set $t (i32.add (local.get $tmp) (local.get $p)))
      (local.set $o (i32.add (local.get $w) (i32.shr_u (local.get $p) (i32.const 1))))
      (local.set $c (local.get $binom))
      (local.set $pw (v128.const f64x2 1 1))
      (local.set $k (i32.add (local.get $deg) (i32.const 1)))
      (loop $up
        (local.set $v (f64x2.mul (f64x2.mul (v128.load64_splat (local.get $c)) (local.get $pw)) (v128.load (local.get $t))))
        (v128.store64_lane 0 (local.get $o) (f32x4.demote_f64x2_zero
          (v128.and (local.get $v) (f64x2.ge (local.get $v) (v128.const f64x2 0x1p-36 0x1p-36)))))
        (local.set $pw (f64x2.mul (local.get $pw) (local.get $s)))
        (local.set $t (i32.add (local.get $t) (local.get $tsb)))
        (local.set $o (i32.add (local.get $o) (local.get $wsb)))
        (local.set $c (i32.add (local.get $c) (i32.const 8)))
        (local.set $k (i32.sub (local.get $k) (i32.const 1)))
        (br_if $up (local.get $k)))
      (local.set $p (i32.add (local.get $p) (i32.const 16)))
      (br_if $points (i32.lt_u (local.get $p) (local.get $end)))))

  ;; `contractWithDerivatives` in f32x4 lanes: 4 points (one vector) per iteration, n a multiple
  ;; of 4; weights, derivative weights, block and the 12 out rows f32 (rows sb bytes apart).
  (func (export "contractWithDerivatives32")
    (param $n i32) (param $sb i32) (param $mx i32) (param $my i32) (param $mz i32)
    (param $wx i32) (param $wy i32) (param $wz i32)
    (param $dx i32) (param $dy i32) (param $dz i32) (param $block i32) (param $out i32)
    (local $po i32) (local $nb i32)
    (local $ia i32) (local $aEnd i32) (local $ib i32) (local $bLen i32) (local $bEnd i32)
    (local $ic i32) (local $q i32) (local $qLen i32) (local $qEnd i32)
    (local $dxOff i32) (local $dyOff i32) (local $dzOff i32)   ;; dx - wx, dy - wy, dz - wz
    (local $s v128) (local $w v128) (local $dw v128)
    (local $ex v128) (local $ey v128) (local $ez v128)         ;; Σ_c wz·d
    (local $px v128) (local $py v128) (local $pz v128)         ;; Σ_c dz·d  (e')
    (local $fx v128) (local $fy v128) (local $fz v128)         ;; Σ_b wy·e
    (local $gx v128) (local $gy v128) (local $gz v128)         ;; Σ_b dy·e
    (local $hx v128) (local $hy v128) (local $hz v128)         ;; Σ_b wy·e'
    (local $Dx v128) (local $Dy v128) (local $Dz v128)
    (local $Sx v128) (local $Sy v128) (local $Sz v128)         ;; ∂D/∂s
    (local $Tx v128) (local $Ty v128) (local $Tz v128)         ;; ∂D/∂t
    (local $Ux v128) (local $Uy v128) (local $Uz v128)         ;; ∂D/∂u

    (local.set $nb (i32.shl (local.get $n) (i32.const 2)))
    (local.set $bLen (i32.mul (local.get $my) (local.get $sb)))
    (local.set $qLen (i32.mul (local.get $mz) (i32.const 12)))
    (local.set $dxOff (i32.sub (local.get $dx) (local.get $wx)))
    (local.set $dyOff (i32.sub (local.get $dy) (local.get $wy)))
    (local.set $dzOff (i32.sub (local.get $dz) (local.get $wz)))
    (local.set $po (i32.const 0))
    (loop $points
      (local.set $Dx (v128.const f32x4 0 0 0 0)) (local.set $Dy (v128.const f32x4 0 0 0 0))
      (local.set $Dz (v128.const f32x4 0 0 0 0)) (local.set $Sx (v128.const f32x4 0 0 0 0))
      (local.set $Sy (v128.const f32x4 0 0 0 0)) (local.set $Sz (v128.const f32x4 0 0 0 0))
      (local.set $Tx (v128.const f32x4 0 0 0 0)) (local.set $Ty (v128.const f32x4 0 0 0 0))
      (local.set $Tz (v128.const f32x4 0 0 0 0)) (local.set $Ux (v128.const f32x4 0 0 0 0))
      (local.set $Uy (v128.const f32x4 0 0 0 0)) (local.set $Uz (v128.const f32x4 0 0 0 0))
      (local.set $ia (i32.add (local.get $wx) (local.get $po)))
      (local.set $aEnd (i32.add (local.get $ia) (i32.mul (local.get $mx) (local.get $sb))))
      (local.set $q (local.get $block))
      (loop $rowsA
        (local.set $fx (v128.const f32x4 0 0 0 0)) (local.set $fy (v128.const f32x4 0 0 0 0))
        (local.set $fz (v128.const f32x4 0 0 0 0)) (local.set $gx (v128.const f32x4 0 0 0 0))
        (local.set $gy (v128.const f32x4 0 0 0 0)) (local.set $gz (v128.const f32x4 0 0 0 0))
        (local.set $hx (v128.const f32x4 0 0 0 0)) (local.set $hy (v128.const f32x4 0 0 0 0))
        (local.set $hz (v128.const f32x4 0 0 0 0))
        (local.set $ib (i32.add (local.get $wy) (local.get $po)))
        (local.set $bEnd (i32.add (local.get $ib) (local.get $bLen)))
        (loop $rowsB
          (local.set $ex (v128.const f32x4 0 0 0 0)) (local.set $ey (v128.const f32x4 0 0 0 0))
          (local.set $ez (v128.const f32x4 0 0 0 0)) (local.set $px (v128.const f32x4 0 0 0 0))
          (local.set $py (v128.const f32x4 0 0 0 0)) (local.set $pz (v128.const f32x4 0 0 0 0))
          (local.set $ic (i32.add (local.get $wz) (local.get $po)))
          (local.set $qEnd (i32.add (local.get $q) (local.get $qLen)))
          (loop $rowsC
            (local.set $w (v128.load (local.get $ic)))
            (local.set $dw (v128.load (i32.add (local.get $ic) (local.get $dzOff))))
            (local.set $s (v128.load32_splat (local.get $q)))
            (local.set $ex (f32x4.add (local.get $ex) (f32x4.mul (local.get $w) (local.get $s))))
            (local.set $px (f32x4.add (local.get $px) (f32x4.mul (local.get $dw) (local.get $s))))
            (local.set $s (v128.load32_splat offset=4 (local.get $q)))
            (local.set $ey (f32x4.add (local.get $ey) (f32x4.mul (local.get $w) (local.get $s))))
            (local.set $py (f32x4.add (local.get $py) (f32x4.mul (local.get $dw) (local.get $s))))
            (local.set $s (v128.load32_splat offset=8 (local.get $q)))
            (local.set $ez (f32x4.add (local.get $ez) (f32x4.mul (local.get $w) (local.get $s))))
            (local.set $pz (f32x4.add (local.get $pz) (f32x4.mul (local.get $dw) (local.get $s))))
            (local.set $ic (i32.add (local.get $ic) (local.get $sb)))
            (local.set $q (i32.add (local.get $q) (i32.const 12)))
            (br_if $rowsC (i32.ne (local.get $q) (local.get $qEnd))))
          (local.set $w (v128.load (local.get $ib)))
          (local.set $dw (v128.load (i32.add (local.get $ib) (local.get $dyOff))))
          (local.set $fx (f32x4.add (local.get $fx) (f32x4.mul (local.get $w) (local.get $ex))))
          (local.set $fy (f32x4.add (local.get $fy) (f32x4.mul (local.get $w) (local.get $ey))))
          (local.set $fz (f32x4.add (local.get $fz) (f32x4.mul (local.get $w) (local.get $ez))))
          (local.set $gx (f32x4.add (local.get $gx) (f32x4.mul (local.get $dw) (local.get $ex))))
          (local.set $gy (f32x4.add (local.get $gy) (f32x4.mul (local.get $dw) (local.get $ey))))
          (local.set $gz (f32x4.add (local.get $gz) (f32x4.mul (local.get $dw) (local.get $ez))))
          (local.set $hx (f32x4.add (local.get $hx) (f32x4.mul (local.get $w) (local.get $px))))
          (local.set $hy (f32x4.add (local.get $hy) (f32x4.mul (local.get $w) (local.get $py))))
          (local.set $hz (f32x4.add (local.get $hz) (f32x4.mul (local.get $w) (local.get $pz))))
          (local.set $ib (i32.add (local.get $ib) (local.get $sb)))
          (br_if $rowsB (i32.ne (local.get $ib) (local.get $bEnd))))
        (local.set $w (v128.load (local.get $ia)))
        (local.set $dw (v128.load (i32.add (local.get $ia) (local.get $dxOff))))
        (local.set $Dx (f32x4.add (local.get $Dx) (f32x4.mul (local.get $w) (local.get $fx))))
        (local.set $Dy (f32x4.add (local.get $Dy) (f32x4.mul (local.get $w) (local.get $fy))))
        (local.set $Dz (f32x4.add (local.get $Dz) (f32x4.mul (local.get $w) (local.get $fz))))
        (local.set $Sx (f32x4.add (local.get $Sx) (f32x4.mul (local.get $dw) (local.get $fx))))
        (local.set $Sy (f32x4.add (local.get $Sy) (f32x4.mul (local.get $dw) (local.get $fy))))
        (local.set $Sz (f32x4.add (local.get $Sz) (f32x4.mul (local.get $dw) (local.get $fz))))
        (local.set $Tx (f32x4.add (local.get $Tx) (f32x4.mul (local.get $w) (local.get $gx))))
        (local.set $Ty (f32x4.add (local.get $Ty) (f32x4.mul (local.get $w) (local.get $gy))))
        (local.set $Tz (f32x4.add (local.get $Tz) (f32x4.mul (local.get $w) (local.get $gz))))
        (local.set $Ux (f32x4.add (local.get $Ux) (f32x4.mul (local.get $w) (local.get $hx))))
        (local.set $Uy (f32x4.add (local.get $Uy) (f32x4.mul (local.get $w) (local.get $hy))))
        (local.set $Uz (f32x4.add (local.get $Uz) (f32x4.mul (local.get $w) (local.get $hz))))
        (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
        (br_if $rowsA (i32.ne (local.get $ia) (local.get $aEnd))))
      ;; 12 f32 out rows, one stride apart
      (local.set $ia (i32.add (local.get $out) (local.get $po)))
      (v128.store (local.get $ia) (local.get $Dx))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Dy))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Dz))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Sx))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Sy))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Sz))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Tx))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Ty))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Tz))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Ux))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Uy))
      (local.set $ia (i32.add (local.get $ia) (local.get $sb)))
      (v128.store (local.get $ia) (local.get $Uz))
      (local.set $po (i32.add (local.get $po) (i32.const 16)))
      (br_if $points (i32.ne (local.get $po) (local.get $nb)))))
)

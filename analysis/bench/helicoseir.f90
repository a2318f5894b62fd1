!----------------------------------------------------------------------------------------------------
! The planar helicoseir as an AUTO-07p boundary value problem (IPS=4), dimensionless (l = g = 1).
! Independent variable z = 1 - s (z = 0 free end, z = 1 top). States:
!   U(1) = tau = tan(phi),  U(2) = tau',  U(3) = z (z' = 1: AUTO's FUNC does not see the mesh variable),
!   U(4) = y, the signed radius.
! Configuration equation (paper eq. 10): z tau'' + 2 tau' + alpha f(tau) = 0, f = tau / sqrt(1 + tau^2);
! radius: y' = -f(tau), so that alpha y = tau + z tau' once y(top) = 0.
! PAR(1) = alpha. PAR(2:4) are output measures (tau_free, y_free, t_top), overspecified in ICP.
!----------------------------------------------------------------------------------------------------

MODULE helicoseir_terms
  IMPLICIT NONE
  ! Below this |z| the state sits on the free end itself, where z tau'' and 2 tau' + alpha f cancel;
  ! Gauss collocation points never come this close, only AUTO's calls at the mesh point z = 0 do.
  DOUBLE PRECISION, PARAMETER :: Z_SINGULAR = 1.0D-12
CONTAINS
  ! f(tau) and its first two derivatives.
  SUBROUTINE slope_sine(tau, f, df, d2f)
    DOUBLE PRECISION, INTENT(IN) :: tau
    DOUBLE PRECISION, INTENT(OUT) :: f, df, d2f
    DOUBLE PRECISION c2, c
    c2 = 1.0D0 / (1.0D0 + tau * tau)
    c = SQRT(c2)
    f = tau * c
    df = c * c2
    d2f = -3.0D0 * tau * df * c2
  END SUBROUTINE slope_sine
END MODULE helicoseir_terms

SUBROUTINE FUNC(NDIM, U, ICP, PAR, IJAC, F, DFDU, DFDP)
  USE helicoseir_terms
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM, ICP(*), IJAC
  DOUBLE PRECISION, INTENT(IN) :: U(NDIM), PAR(*)
  DOUBLE PRECISION, INTENT(OUT) :: F(NDIM)
  DOUBLE PRECISION, INTENT(INOUT) :: DFDU(NDIM, NDIM), DFDP(NDIM, *)
  DOUBLE PRECISION alpha, z, fv, df, d2f, numerator
  LOGICAL at_free_end

  alpha = PAR(1)
  z = U(3)
  at_free_end = ABS(z) < Z_SINGULAR
  CALL slope_sine(U(1), fv, df, d2f)
  F(1) = U(2)
  F(3) = 1.0D0
  F(4) = -fv
  IF (at_free_end) THEN
    ! Regular limit: differentiating the equation at z = 0 gives 3 tau''(0) = -alpha f'(tau) tau'(0).
    F(2) = -alpha * df * U(2) / 3.0D0
  ELSE
    numerator = 2.0D0 * U(2) + alpha * fv
    F(2) = -numerator / z
  END IF
  IF (IJAC == 0) RETURN

  DFDU(1:NDIM, 1:NDIM) = 0.0D0
  DFDU(1, 2) = 1.0D0
  DFDU(4, 1) = -df
  IF (at_free_end) THEN
    ! d/dz of the limit (it needs tau'''(0)) is left out: z is pinned to 0 there by its boundary condition.
    DFDU(2, 1) = -alpha * d2f * U(2) / 3.0D0
    DFDU(2, 2) = -alpha * df / 3.0D0
  ELSE
    DFDU(2, 1) = -alpha * df / z
    DFDU(2, 2) = -2.0D0 / z
    DFDU(2, 3) = numerator / (z * z)
  END IF
  IF (IJAC == 1) RETURN

  DFDP(1:NDIM, 1:4) = 0.0D0
  IF (at_free_end) THEN
    DFDP(2, 1) = -df * U(2) / 3.0D0
  ELSE
    DFDP(2, 1) = -fv / z
  END IF
END SUBROUTINE FUNC

! The vertical chain at a small alpha, below the first branch point alpha_1 = 1.4458.
SUBROUTINE STPNT(NDIM, U, PAR, T)
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM
  DOUBLE PRECISION, INTENT(INOUT) :: U(NDIM), PAR(*)
  DOUBLE PRECISION, INTENT(IN) :: T
  PAR(1:4) = (/ 0.5D0, 0.0D0, 0.0D0, 0.0D0 /)
  U(1:NDIM) = (/ 0.0D0, 0.0D0, T, 0.0D0 /)
END SUBROUTINE STPNT

! Free end (U0, z = 0): bounded solution 2 tau' + alpha f(tau) = 0, and z = 0.
! Top (U1, z = 1): y = 0, i.e. tau + tau' = 0, and the radius' integration constant y = 0.
SUBROUTINE BCND(NDIM, PAR, ICP, NBC, U0, U1, FB, IJAC, DBC)
  USE helicoseir_terms
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM, ICP(*), NBC, IJAC
  DOUBLE PRECISION, INTENT(IN) :: PAR(*), U0(NDIM), U1(NDIM)
  DOUBLE PRECISION, INTENT(OUT) :: FB(NBC)
  DOUBLE PRECISION, INTENT(INOUT) :: DBC(NBC, *)
  DOUBLE PRECISION fv, df, d2f

  CALL slope_sine(U0(1), fv, df, d2f)
  FB(1) = 2.0D0 * U0(2) + PAR(1) * fv
  FB(2) = U0(3)
  FB(3) = U1(1) + U1(2)
  FB(4) = U1(4)
  IF (IJAC == 0) RETURN

  DBC(1:NBC, 1:2 * NDIM) = 0.0D0
  DBC(1, 1) = PAR(1) * df
  DBC(1, 2) = 2.0D0
  DBC(2, 3) = 1.0D0
  DBC(3, NDIM + 1) = 1.0D0
  DBC(3, NDIM + 2) = 1.0D0
  DBC(4, NDIM + 4) = 1.0D0
  IF (IJAC == 1) RETURN

  DBC(1:NBC, 2 * NDIM + 1:2 * NDIM + 4) = 0.0D0
  DBC(1, 2 * NDIM + 1) = fv
END SUBROUTINE BCND

SUBROUTINE ICND
END SUBROUTINE ICND

SUBROUTINE FOPT
END SUBROUTINE FOPT

! The quantities helicoseir reports, so that they appear in the branch output beside alpha.
SUBROUTINE PVLS(NDIM, U, PAR)
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM
  DOUBLE PRECISION, INTENT(IN) :: U(NDIM)
  DOUBLE PRECISION, INTENT(INOUT) :: PAR(*)
  DOUBLE PRECISION, EXTERNAL :: GETP
  PAR(2) = GETP('BV0', 1, U)
  PAR(3) = GETP('BV0', 4, U)
  PAR(4) = GETP('BV1', 1, U)
END SUBROUTINE PVLS

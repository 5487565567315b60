"""Numeric functions of the equations of motion, generated from the SymPy derivation.

Do not edit: ``python -m gearlib.model.codegen`` (``make derived``) rewrites this file from
:func:`gearlib.model.equations.derive_equations`; :mod:`gearlib.model.codegen` says when it is used.
"""
# fmt: off
# ruff: noqa
from numpy import array

DERIVATION_KEY = '9ae03a88267d1b81e8214af93deff2aef5cfaa6c7556a82ec2d82b7eee5a2cd6'
SYMPY_VERSION = '1.14.0'
PARAMETER_NAMES = ('I_p', 'I_g', 'm_p', 'm_g', 'r_bp', 'r_bg', 'k_xp', 'k_yp', 'k_xg', 'k_yg', 'c_xp', 'c_yp', 'c_xg', 'c_yg', 'T_p0', 'T_g', 'k_fb', 'omega_p', 'sigma')
COEFFICIENT_NAMES = ('K_m', 'C_m', 'mu', 'a_p', 'a_g')
N_REDUCED_POSITIONS = 5
N_POSITIONS = 6


def A_reduced(I_p, I_g, m_p, m_g, r_bp, r_bg, k_xp, k_yp, k_xg, k_yg, c_xp, c_yp, c_xg, c_yg, T_p0, T_g, k_fb, omega_p, sigma, K_m, C_m, mu, a_p, a_g):
    x0 = I_p**(-1.0)
    x1 = K_m*a_p + K_m*r_bp
    x2 = -x0*x1
    x3 = C_m*a_p
    x4 = C_m*r_bp
    x5 = r_bg*x4
    x6 = x3 + x4
    x7 = I_g**(-1.0)
    x8 = a_g*sigma
    x9 = K_m*r_bg + K_m*x8
    x10 = x7*x9
    x11 = C_m*r_bg
    x12 = C_m*x8 + x11
    x13 = m_p**(-1.0)
    x14 = K_m*x13
    x15 = x13*x4
    x16 = x11*x13
    x17 = C_m*x13
    x18 = m_g**(-1.0)
    x19 = K_m*x18
    x20 = x18*x4
    x21 = x11*x18
    x22 = C_m*x18
    x23 = mu*x14
    x24 = mu*x17
    x25 = mu*x19
    x26 = -x25
    x27 = mu*x22
    return array([[0, 0, 0, 0, 0, r_bp, -r_bg, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1], [x2, x2, x0*x1, 0, 0, -x0*(C_m*r_bp**2 + k_fb + r_bp*x3), -x0*(-r_bg*x3 - x5), -x0*x6, x0*x6, 0, 0], [x10, x10, -x7*x9, 0, 0, -x7*(-x4*x8 - x5), -x7*(C_m*r_bg**2 + x11*x8), x12*x7, -x12*x7, 0, 0], [-x14, -x13*(K_m + k_yp), x14, 0, 0, -x15, x16, -x13*(C_m + c_yp), x17, 0, 0], [x19, x19, -x18*(K_m + k_yg), 0, 0, x20, -x21, x22, -x18*(C_m + c_yg), 0, 0], [x23, x23, -x23, -k_xp*x13, 0, mu*x15, -mu*x16, x24, -x24, -c_xp*x13, 0], [x26, x26, x25, 0, -k_xg*x18, -mu*x20, mu*x21, -x27, x27, 0, -c_xg*x18]])


def b_reduced(I_p, I_g, m_p, m_g, r_bp, r_bg, k_xp, k_yp, k_xg, k_yg, c_xp, c_yp, c_xg, c_yg, T_p0, T_g, k_fb, omega_p, sigma, K_m, C_m, mu, a_p, a_g):
    return array([[0], [0], [0], [0], [0], [T_p0/I_p], [-T_g/I_g], [0], [0], [0], [0]])


def A_full(I_p, I_g, m_p, m_g, r_bp, r_bg, k_xp, k_yp, k_xg, k_yg, c_xp, c_yp, c_xg, c_yg, T_p0, T_g, k_fb, omega_p, sigma, K_m, C_m, mu, a_p, a_g):
    x0 = I_p**(-1.0)
    x1 = K_m*a_p
    x2 = r_bp**2
    x3 = K_m*r_bp
    x4 = r_bg*x3
    x5 = x1 + x3
    x6 = C_m*a_p
    x7 = C_m*r_bp
    x8 = r_bg*x7
    x9 = x6 + x7
    x10 = I_g**(-1.0)
    x11 = a_g*sigma
    x12 = r_bg**2
    x13 = K_m*r_bg
    x14 = K_m*x11 + x13
    x15 = C_m*r_bg
    x16 = C_m*x11 + x15
    x17 = m_p**(-1.0)
    x18 = x17*x3
    x19 = x13*x17
    x20 = K_m*x17
    x21 = x17*x7
    x22 = x15*x17
    x23 = C_m*x17
    x24 = m_g**(-1.0)
    x25 = x24*x3
    x26 = x13*x24
    x27 = K_m*x24
    x28 = x24*x7
    x29 = x15*x24
    x30 = C_m*x24
    x31 = mu*x20
    x32 = mu*x23
    x33 = mu*x27
    x34 = mu*x30
    return array([[0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1], [-x0*(K_m*x2 + r_bp*x1), -x0*(-r_bg*x1 - x4), -x0*x5, x0*x5, 0, 0, -x0*(C_m*x2 + k_fb + r_bp*x6), -x0*(-r_bg*x6 - x8), -x0*x9, x0*x9, 0, 0], [-x10*(-x11*x3 - x4), -x10*(K_m*x12 + x11*x13), x10*x14, -x10*x14, 0, 0, -x10*(-x11*x7 - x8), -x10*(C_m*x12 + x11*x15), x10*x16, -x10*x16, 0, 0], [-x18, x19, -x17*(K_m + k_yp), x20, 0, 0, -x21, x22, -x17*(C_m + c_yp), x23, 0, 0], [x25, -x26, x27, -x24*(K_m + k_yg), 0, 0, x28, -x29, x30, -x24*(C_m + c_yg), 0, 0], [mu*x18, -mu*x19, x31, -x31, -k_xp*x17, 0, mu*x21, -mu*x22, x32, -x32, -c_xp*x17, 0], [-mu*x25, mu*x26, -x33, x33, 0, -k_xg*x24, -mu*x28, mu*x29, -x34, x34, 0, -c_xg*x24]])


def b_full(I_p, I_g, m_p, m_g, r_bp, r_bg, k_xp, k_yp, k_xg, k_yg, c_xp, c_yp, c_xg, c_yg, T_p0, T_g, k_fb, omega_p, sigma, K_m, C_m, mu, a_p, a_g):
    return array([[0], [0], [0], [0], [0], [0], [T_p0/I_p], [-T_g/I_g], [0], [0], [0], [0]])


def mesh_row_reduced(I_p, I_g, m_p, m_g, r_bp, r_bg, k_xp, k_yp, k_xg, k_yg, c_xp, c_yp, c_xg, c_yg, T_p0, T_g, k_fb, omega_p, sigma, K_m, C_m, mu, a_p, a_g):
    return array([[K_m, K_m, -K_m, 0, 0, C_m*r_bp, -C_m*r_bg, C_m, -C_m, 0, 0]])


def mesh_row_full(I_p, I_g, m_p, m_g, r_bp, r_bg, k_xp, k_yp, k_xg, k_yg, c_xp, c_yp, c_xg, c_yg, T_p0, T_g, k_fb, omega_p, sigma, K_m, C_m, mu, a_p, a_g):
    return array([[K_m*r_bp, -K_m*r_bg, K_m, -K_m, 0, 0, C_m*r_bp, -C_m*r_bg, C_m, -C_m, 0, 0]])


def excitation_reduced(I_p, I_g, m_p, m_g, r_bp, r_bg, k_xp, k_yp, k_xg, k_yg, c_xp, c_yp, c_xg, c_yg, T_p0, T_g, k_fb, omega_p, sigma, K_m, C_m, mu, a_p, a_g):
    return array([[0], [0], [0], [0], [0], [-r_bp/I_p], [r_bg/I_g], [-1/m_p], [m_g**(-1.0)], [0], [0]])


def mass_matrix(I_p, I_g, m_p, m_g, r_bp, r_bg, k_xp, k_yp, k_xg, k_yg, c_xp, c_yp, c_xg, c_yg, T_p0, T_g, k_fb, omega_p, sigma, K_m, C_m, mu, a_p, a_g):
    return array([[I_p, 0, 0, 0, 0, 0], [0, I_g, 0, 0, 0, 0], [0, 0, m_p, 0, 0, 0], [0, 0, 0, m_g, 0, 0], [0, 0, 0, 0, m_p, 0], [0, 0, 0, 0, 0, m_g]])


def friction_power_factor(I_p, I_g, m_p, m_g, r_bp, r_bg, k_xp, k_yp, k_xg, k_yg, c_xp, c_yp, c_xg, c_yg, T_p0, T_g, k_fb, omega_p, sigma, K_m, C_m, mu, a_p, a_g):
    return omega_p*(a_g*r_bp*sigma - a_p*r_bg)/r_bg

//! The sun's direction from the time of day: the day's path across the sky for an observer
//! at a latitude, with the sun at a declination. World axes: x east, y up, -z north.

use glam::DVec3;

/// A day's path of the sun.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SunPath {
    /// The observer's latitude, radians.
    pub latitude: f64,
    /// The sun's declination, radians.
    pub declination: f64,
}

impl SunPath {
    /// Unit direction towards the sun at `hours` after midnight (local solar time): the hour
    /// angle is 15 degrees an hour from noon, when the sun crosses the meridian.
    pub fn towards_sun(&self, hours: f64) -> DVec3 {
        let hour_angle = (hours - 12.0) * 15f64.to_radians();
        let (sin_lat, cos_lat) = self.latitude.sin_cos();
        let (sin_dec, cos_dec) = self.declination.sin_cos();
        let east = -cos_dec * hour_angle.sin();
        let north = sin_dec * cos_lat - cos_dec * hour_angle.cos() * sin_lat;
        let up = sin_lat * sin_dec + cos_lat * cos_dec * hour_angle.cos();
        DVec3::new(east, up, -north).normalize()
    }

    /// The sun's elevation above the horizon at `hours`, radians (negative at night).
    pub fn elevation(&self, hours: f64) -> f64 {
        self.towards_sun(hours).y.clamp(-1.0, 1.0).asin()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn path(latitude: f64, declination: f64) -> SunPath {
        SunPath {
            latitude: latitude.to_radians(),
            declination: declination.to_radians(),
        }
    }

    #[test]
    fn noon_at_the_equinox_stands_at_ninety_less_the_latitude_due_south() {
        let sun = path(40.0, 0.0).towards_sun(12.0);
        assert!((sun.y.asin().to_degrees() - 50.0).abs() < 1e-9, "{sun}");
        assert!(sun.x.abs() < 1e-12 && sun.z > 0.0, "south is +z: {sun}");
    }

    #[test]
    fn the_sun_rises_in_the_east_and_sets_in_the_west_at_six_at_the_equinox() {
        let p = path(40.0, 0.0);
        assert!(p.elevation(6.0).abs() < 1e-12 && p.towards_sun(6.0).x > 0.999);
        assert!(p.elevation(18.0).abs() < 1e-12 && p.towards_sun(18.0).x < -0.999);
        assert!(p.elevation(0.0) < 0.0, "midnight is below the horizon");
    }

    #[test]
    fn at_the_pole_the_elevation_is_the_declination_all_day() {
        let p = path(90.0, 10.0);
        for h in [0.0, 5.0, 12.0, 19.0] {
            assert!((p.elevation(h).to_degrees() - 10.0).abs() < 1e-9);
        }
    }
}

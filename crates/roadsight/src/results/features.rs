//! The GeoJSON files roadsight writes (RFC 7946), built with the `geojson` crate's types: a
//! result's `sensors.geojson`, a site's `roads.geojson` and `poles.geojson`, a city's
//! `city.geojson`. Each feature's properties are a type of this module, and every file has a
//! JSON Schema in `schema/` ([`Collection`]'s, for that type).
//!
//! Coordinates are WGS84 longitude, latitude where the site is geo-referenced; else site
//! coordinates in metres, and the collection carries a `crs` member (the GeoJSON 2008 form QGIS
//! and GDAL read) naming that frame.

use std::marker::PhantomData;

use schemars::JsonSchema;
use serde::Serialize;

use crate::sensor::Pose;

/// A feature collection whose features' properties are `P`, with an optional `crs` member.
pub struct Collection<P> {
    inner: geojson::FeatureCollection,
    of: PhantomData<P>,
}

impl<P: Serialize> Collection<P> {
    /// An empty collection; `crs` names the frame of coordinates that are not WGS84.
    pub fn new(crs: Option<&str>) -> Collection<P> {
        let foreign_members = crs.map(|name| {
            let mut m = geojson::JsonObject::new();
            m.insert(
                "crs".into(),
                serde_json::json!({"type": "name", "properties": {"name": name}}),
            );
            m
        });
        Collection {
            inner: geojson::FeatureCollection {
                bbox: None,
                features: Vec::new(),
                foreign_members,
            },
            of: PhantomData,
        }
    }

    /// Adds a point at `xy` with `properties`.
    pub fn point(&mut self, xy: [f64; 2], properties: &P) {
        self.push(geojson::Geometry::new_point(xy), properties);
    }

    /// Adds a polygon of the ring `ring` (closed here when its last point is not its first).
    pub fn polygon(&mut self, mut ring: Vec<[f64; 2]>, properties: &P) {
        if let (Some(&first), Some(&last)) = (ring.first(), ring.last())
            && first != last
        {
            ring.push(first);
        }
        self.push(geojson::Geometry::new_polygon([ring]), properties);
    }

    fn push(&mut self, geometry: geojson::Geometry, properties: &P) {
        // Property types are structs of numbers and strings, which serialise to an object.
        let properties = match serde_json::to_value(properties) {
            Ok(serde_json::Value::Object(m)) => Some(m),
            _ => Some(geojson::JsonObject::new()),
        };
        self.inner.features.push(geojson::Feature {
            geometry: Some(geometry),
            properties,
            ..geojson::Feature::default()
        });
    }

    /// The collection as a file's text (one line, then a newline).
    pub fn to_text(&self) -> String {
        format!("{}\n", self.inner)
    }

    /// The collection as JSON.
    pub fn to_value(&self) -> serde_json::Value {
        serde_json::to_value(&self.inner).unwrap_or_default()
    }
}

impl<P: JsonSchema> JsonSchema for Collection<P> {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        format!("FeatureCollectionOf{}", P::schema_name()).into()
    }

    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let properties = serde_json::Value::from(g.subschema_for::<P>());
        schemars::json_schema!({
            "description": "A GeoJSON FeatureCollection (RFC 7946); coordinates are WGS84 longitude, latitude, or, with a `crs` member, in the frame it names (metres).",
            "type": "object",
            "required": ["type", "features"],
            "properties": {
                "type": {"const": "FeatureCollection"},
                "crs": {
                    "type": "object",
                    "required": ["type", "properties"],
                    "properties": {
                        "type": {"const": "name"},
                        "properties": {"type": "object", "required": ["name"], "properties": {"name": {"type": "string"}}},
                    },
                },
                "features": {
                    "type": "array",
                    "items": {
                        "type": "object",
                        "required": ["type", "geometry", "properties"],
                        "properties": {
                            "type": {"const": "Feature"},
                            "geometry": {
                                "type": "object",
                                "required": ["type", "coordinates"],
                                "properties": {"type": {"enum": ["Point", "Polygon"]}, "coordinates": {"type": "array"}},
                            },
                            "properties": properties,
                        },
                    },
                },
            },
        })
    }
}

/// A feature of `sensors.geojson`, told apart by its `kind`.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SensorFeature {
    /// A sensor, at its position.
    Sensor {
        /// Its label.
        label: String,
        /// Its model.
        model: String,
        /// Its pose (x, y, z in metres; roll, pitch, yaw in degrees), in the site frame.
        #[serde(flatten)]
        pose: Pose,
        /// What it sees alone.
        alone: f64,
        /// What it adds to the others.
        gain: f64,
        /// Its mast, from 1 (none when not on one).
        mast: Option<usize>,
    },
    /// Its field of view on a horizontal plane: the sector of its horizontal field of view at
    /// its range (a disc for 360°).
    FieldOfView {
        /// The sensor's label.
        label: String,
        /// Its range, m.
        range_m: f64,
        /// Its horizontal field of view, degrees.
        hfov_deg: f64,
    },
    /// A mast, at its first sensor's position.
    Mast {
        /// The mast's number, from 1.
        mast: usize,
        /// The sensors on it.
        sensors: usize,
    },
}

impl SensorFeature {
    /// A sensor's feature.
    pub fn sensor(
        label: &str,
        model: &str,
        p: &Pose,
        alone: f64,
        gain: f64,
        mast: Option<usize>,
    ) -> SensorFeature {
        SensorFeature::Sensor {
            label: label.into(),
            model: model.into(),
            pose: *p,
            alone,
            gain,
            mast,
        }
    }
}

/// A road surface of a site (`roads.geojson`): a polygon without properties.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct Road {}

/// A pole, lamp, signal or mast of a site (`poles.geojson`).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct Pole {
    /// What OpenStreetMap maps it as (`traffic_signals`, `street_lamp`, ...).
    pub kind: String,
    /// Its OpenStreetMap node id.
    pub osm_id: i64,
    /// The height of its mount, m in the site frame.
    pub z: f64,
}

/// One placed sensor of a city plan (`city.geojson`).
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct CitySensor {
    /// The junction's id.
    pub site: String,
    /// Its rank at the junction, from 1.
    pub rank: usize,
    /// Its model.
    pub model: String,
    /// Its pose in the site's frame (metres, degrees).
    #[serde(flatten)]
    pub pose: Pose,
    /// The LO it adds to those ranked before it.
    pub gain: usize,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rings_are_closed_and_the_crs_is_a_foreign_member() {
        let mut c = Collection::<Road>::new(Some("local site frame (metres)"));
        c.polygon(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], &Road {});
        let v = c.to_value();
        assert_eq!(v["type"], "FeatureCollection");
        assert_eq!(v["crs"]["properties"]["name"], "local site frame (metres)");
        let ring = &v["features"][0]["geometry"]["coordinates"][0];
        assert_eq!(ring.as_array().unwrap().len(), 4);
        assert_eq!(ring[0], ring[3]);
        assert_eq!(v["features"][0]["properties"], serde_json::json!({}));
        let back: geojson::GeoJson = c.to_text().parse().unwrap();
        assert!(matches!(back, geojson::GeoJson::FeatureCollection(_)));
    }

    #[test]
    fn a_sensor_feature_is_tagged_by_kind() {
        let mut c = Collection::new(None);
        c.point(
            [1.0, 2.0],
            &SensorFeature::Mast {
                mast: 1,
                sensors: 2,
            },
        );
        let v = c.to_value();
        assert!(v.get("crs").is_none());
        assert_eq!(
            v["features"][0]["properties"],
            serde_json::json!({"kind": "mast", "mast": 1, "sensors": 2})
        );
        assert_eq!(v["features"][0]["geometry"]["type"], "Point");
    }
}
